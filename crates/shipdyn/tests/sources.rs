//! VALIDATION of each force model and of the IMO limits against the source it implements, with
//! the numbers taken from that source, not from the program:
//!
//! - IMO MSC.137(76) (2002), Standards for ship manoeuvrability, §5 (criteria) — the limits;
//! - Isherwood (1972), Trans. RINA 115, Tables 1–3 — wind coefficients at given angles;
//! - Fujiwara, Ueno & Ikeda (2005), J. JASNAOE 2, eqs. 7, 8, 12, 14–22, 25 and Table 3 — wind
//!   coefficients from the physical components, worked by hand for container300;
//! - Sasaki et al. (2008) as printed in seed 001 eqs. 19–21 — added resistance, worked by hand;
//! - Ankudinov & Jakobsen as printed in seed 000 eq. 36 — mean drift forces, worked by hand.
//!
//! Every expected value below is written out from the source (table rows, formula and the ship
//! data of the ship file), so a change of a coefficient, a factor or a limit in the code fails
//! here. Tolerances are floating-point ones (1e-9 relative): the sources are exact formulas and
//! tables, so there is no measurement scatter to allow for.

use shipdyn::environment::Calm;
use shipdyn::imo::{check, zigzag_10_first_limit_deg, zigzag_10_second_limit_deg};
use shipdyn::manoeuvre::{turning_circle, TurningSettings};
use shipdyn::{BodyVelocity, Ship};

const G: f64 = 9.80665;

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * b.abs().max(1e-12),
        "{what}: program {a}, source {b}"
    );
}

// ---------------------------------------------------------------------------------------------
// IMO MSC.137(76)
// ---------------------------------------------------------------------------------------------

/// MSC.137(76) §5.2.2: first overshoot of the 10°/10° zigzag ≤ 10° if L/V < 10 s, ≤ 20° if
/// L/V ≥ 30 s, and ≤ (5 + ½ L/V)° in between; second overshoot ≤ 15° above those (25°,
/// (17.5 + 0.75 L/V)°, 40°).
#[test]
fn imo_zigzag_limits_are_the_resolution_values() {
    for (lv, first, second) in [
        (0.0, 10.0, 25.0),
        (5.0, 10.0, 25.0),
        (9.99, 10.0, 25.0),
        (10.0, 10.0, 25.0),
        (12.0, 11.0, 26.5),
        (20.0, 15.0, 32.5),
        (29.0, 19.5, 39.25),
        (30.0, 20.0, 40.0),
        (40.1, 20.0, 40.0),
        (400.0, 20.0, 40.0),
    ] {
        close(
            zigzag_10_first_limit_deg(lv),
            first,
            &format!("1st at L/V {lv}"),
        );
        close(
            zigzag_10_second_limit_deg(lv),
            second,
            &format!("2nd at L/V {lv}"),
        );
    }
}

/// MSC.137(76) §5.2.1 turning ability: advance ≤ 4.5 L, tactical diameter ≤ 5 L; §5.2.2
/// initial turning: ≤ 2.5 L travelled by 10° heading change with 10° rudder; §5.2.3 yaw
/// checking (limits above, KVLCC2 L/V = 320 m / 7.97 m/s = 40.1 s); 20°/20° zigzag first
/// overshoot ≤ 25°. Each verdict is `value <= limit`.
#[test]
fn imo_report_uses_the_resolution_limits() {
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let r = check(&ship, 0.5).unwrap();
    let lv = 320.0 / (15.5 * 1852.0 / 3600.0);
    close(r.l_over_v_s, lv, "L/V");
    for (key, limit, unit) in [
        ("turning_advance", 4.5, "L"),
        ("turning_tactical_diameter", 5.0, "L"),
        ("initial_turning", 2.5, "L"),
        ("yaw_checking_10_10_first", 20.0, "deg"),
        ("yaw_checking_10_10_second", 40.0, "deg"),
        ("yaw_checking_20_20_first", 25.0, "deg"),
    ] {
        let c = r.get(key).unwrap_or_else(|| panic!("no {key}"));
        close(c.limit, limit, key);
        assert_eq!(c.unit, unit, "{key}");
        assert!(
            c.value.is_finite() && c.value > 0.0,
            "{key} value {}",
            c.value
        );
        assert_eq!(c.pass, c.value <= c.limit, "{key}");
    }
    // The turning values are the worse side of the 35° turns (MARIN: 3.10 / 3.02 L advance).
    let adv = r.get("turning_advance").unwrap().value;
    let td = r.get("turning_tactical_diameter").unwrap().value;
    let (mut adv_max, mut td_max) = (0.0f64, 0.0f64);
    for side in [1.0, -1.0] {
        let t = turning_circle(
            &ship,
            &Calm,
            &TurningSettings::new(side * 35f64.to_radians(), 0.5),
        )
        .unwrap();
        adv_max = adv_max.max(t.advance().unwrap() / 320.0);
        td_max = td_max.max(t.tactical_diameter().unwrap() / 320.0);
    }
    close(adv, adv_max, "advance of the worse side");
    close(td, td_max, "tactical diameter of the worse side");
    assert!(td > 2.9 && td < 3.6, "TD {td} L");
    assert!(adv > 2.9 && adv < 3.3, "advance {adv} L");
    // Initial turning: the distance sailed until the heading has changed by 10° with 10°
    // rudder, in ship lengths; at least the straight-line distance to that point and at most
    // what the approach speed covers in that time.
    let mut init = TurningSettings::new(10f64.to_radians(), 0.5);
    init.max_heading_change = 10f64.to_radians();
    let e = *turning_circle(&ship, &Calm, &init)
        .unwrap()
        .event(10.0)
        .unwrap();
    let reach = r.get("initial_turning").unwrap().value;
    close(reach * 320.0, e.reach, "initial turning reach");
    assert!(e.reach >= e.advance.hypot(e.transfer) - 1e-9);
    assert!(e.reach <= 15.5 * 1852.0 / 3600.0 * e.t + 1e-9);
    assert!(reach > 1.0 && reach < 2.5, "reach {reach} L");
    assert!(r.get("course_keeping_pull_out").is_some());
    assert_eq!(r.not_assessed.len(), 1);
}

/// A ship that misses a limit fails that criterion and the whole check: the 7 m model at
/// model scale has L/V = 5.9 s, so its 10/10 limits are the fixed 10° and 25°; raising the
/// advance limit tenfold (4.5 → 45 L) or similar would let nothing fail, so check a failing
/// case too: KVLCC2 with an eighth of its rudder area turns wider than 4.5 L and 5 L.
#[test]
fn imo_check_fails_a_ship_outside_the_limits() {
    let model = Ship::load("kvlcc2", "model").unwrap();
    let r = check(&model, 0.5 / 45.714f64.sqrt()).unwrap();
    close(
        r.get("yaw_checking_10_10_first").unwrap().limit,
        10.0,
        "model 1st",
    );
    close(
        r.get("yaw_checking_10_10_second").unwrap().limit,
        25.0,
        "model 2nd",
    );

    // An eighth of the rudder area: the turn widens beyond the IMO limits.
    let text = include_str!("../../../ships/kvlcc2.toml")
        .replace("rudder_area_m2 = 112.5", "rudder_area_m2 = 14.0");
    let weak = shipdyn::ShipFile::from_toml(&text, "weak rudder")
        .unwrap()
        .build("full")
        .unwrap();
    let r = check(&weak, 1.0).unwrap();
    let adv = r.get("turning_advance").unwrap();
    let td = r.get("turning_tactical_diameter").unwrap();
    println!("small rudder: advance {} L, TD {} L", adv.value, td.value);
    assert!(adv.value > 4.5 && !adv.pass, "advance {}", adv.value);
    assert!(td.value > 5.0 && !td.pass, "TD {}", td.value);
    assert!(!r.all_pass());
}

// ---------------------------------------------------------------------------------------------
// Isherwood (1972)
// ---------------------------------------------------------------------------------------------

/// Isherwood (1972) Table 1 (A0..A6), Table 2 (B0..B6), Table 3 (C0..C5) at γ = 30°, 90°, 150°
/// (the rows as printed; also in Fossen's MSS `isherwood72.m`).
/// One table row: angle [deg], A0..A6, B0..B6, C0..C5.
type Row = (f64, [f64; 7], [f64; 7], [f64; 6]);

// 3.14 in Table 1 at 150° is a regression coefficient, not π.
#[allow(clippy::approx_constant)]
const ROWS: [Row; 3] = [
    (
        30.0,
        [1.965, -4.81, 0.243, -0.154, 0.0, 0.0, 0.041],
        [0.225, 1.38, 0.0, 0.023, 0.0, -0.29, 0.0],
        [0.2258, 0.245, 0.0, 0.0, 0.0, -0.380],
    ),
    (
        90.0,
        [0.355, 0.0, 0.0, 0.0, -0.247, 0.0, 0.018],
        [0.889, 0.0, 0.138, 0.0, 0.0, -0.66, 0.0],
        [0.2627, 0.0, 0.0, 0.0, 0.0, -0.508],
    ),
    (
        150.0,
        [-0.723, 3.14, 0.0, 0.064, -0.475, 0.0, -0.032],
        [0.536, 0.0, 0.176, -0.029, -0.163, 0.0, 0.27],
        [0.0552, 0.0, -0.0381, 0.0109, 0.0689, -0.476],
    ),
];

/// KVLCC2's wind block (ships/kvlcc2.toml): A_T 1200 m², A_L 3900 m², A_SS 1000 m², centroid
/// 180 m from the bow, M = 1, L_OA = 1.03 Lpp = 329.6 m (the file's default), S = L_OA +
/// 2 A_L / L_OA (the file's default), B = 58 m, ρ_air = 1.225 kg/m³.
fn isherwood_kvlcc2(a: &[f64; 7], b: &[f64; 7], c: &[f64; 6]) -> [f64; 3] {
    let (at, al, ass, cc, m, beam) = (1200.0, 3900.0, 1000.0, 180.0, 1.0, 58.0);
    let loa = 1.03 * 320.0;
    let s = loa + 2.0 * al / loa;
    let x = [
        2.0 * al / (loa * loa),
        2.0 * at / (beam * beam),
        loa / beam,
        s / loa,
        cc / loa,
    ];
    let cx =
        -(a[0] + a[1] * x[0] + a[2] * x[1] + a[3] * x[2] + a[4] * x[3] + a[5] * x[4] + a[6] * m);
    let cy = b[0]
        + b[1] * x[0]
        + b[2] * x[1]
        + b[3] * x[2]
        + b[4] * x[3]
        + b[5] * x[4]
        + b[6] * ass / al;
    let cn = c[0] + c[1] * x[0] + c[2] * x[1] + c[3] * x[2] + c[4] * x[3] + c[5] * x[4];
    [cx, cy, cn]
}

#[test]
fn isherwood_coefficients_at_table_angles() {
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let w = ship.wind.as_ref().unwrap();
    for (deg, a, b, c) in ROWS {
        let want = isherwood_kvlcc2(&a, &b, &c);
        let got = w.coefficients(deg.to_radians());
        println!(
            "{deg} deg: C_X {:.4} C_Y {:.4} C_N {:.4}",
            want[0], want[1], want[2]
        );
        for k in 0..3 {
            close(got[k], want[k], &format!("coefficient {k} at {deg} deg"));
        }
    }
    // Beam wind: Isherwood's C_Y is positive (force away from the wind), C_X small.
    let beam = isherwood_kvlcc2(&ROWS[1].1, &ROWS[1].2, &ROWS[1].3);
    assert!(beam[1] > 0.5 && beam[1] < 1.0, "C_Y(90) {}", beam[1]);
}

/// Forces at a ship at rest in a 20 m/s wind: X = ½ ρ_a U² A_T C_X, Y = ½ ρ_a U² A_L C_Y,
/// N = ½ ρ_a U² A_L L_OA C_N (seed 000 eqs. 32–33), wind from starboard pushing to port and,
/// with the centroid aft of midship, turning the bow into the wind.
#[test]
fn isherwood_forces_on_a_ship_at_rest() {
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let w = ship.wind.as_ref().unwrap();
    let q = 0.5 * 1.225 * 20.0 * 20.0;
    for (deg, a, b, c) in ROWS {
        let [cx, cy, cn] = isherwood_kvlcc2(&a, &b, &c);
        for side in [1.0, -1.0] {
            let f = w.forces(20.0, side * deg.to_radians(), 0.0, 0.0, 0.0);
            close(f.x, q * 1200.0 * cx, &format!("X at {deg}"));
            close(f.y, -side * q * 3900.0 * cy, &format!("Y at {deg}"));
            close(
                f.n,
                -side * q * 3900.0 * 1.03 * 320.0 * cn,
                &format!("N at {deg}"),
            );
        }
    }
    // Beam wind from starboard: C_Y(90°) = 0.627, about 0.6 MN to port.
    let f = w.forces(20.0, 90f64.to_radians(), 0.0, 0.0, 0.0);
    assert!(f.y < -0.55e6 && f.y > -0.65e6, "Y {}", f.y);
    // Linear interpolation between table rows (Isherwood's coefficients are given at 10°).
    let mid = w.coefficients(95f64.to_radians());
    let (lo, hi) = (
        w.coefficients(90f64.to_radians()),
        w.coefficients(100f64.to_radians()),
    );
    for k in 0..3 {
        close(mid[k], 0.5 * (lo[k] + hi[k]), "interpolation at 95 deg");
    }
}

/// The apparent wind on a moving ship: 10 m/s true wind from the starboard beam on a ship
/// making 10 m/s ahead is 14.1 m/s from 45° on the starboard bow (seed 000 eq. 34).
#[test]
fn apparent_wind_on_a_moving_ship() {
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let w = ship.wind.as_ref().unwrap();
    let f = w.forces(10.0, 90f64.to_radians(), 0.0, 10.0, 0.0);
    let q = 0.5 * 1.225 * 200.0;
    let [cx, cy, cn] = w.coefficients(45f64.to_radians());
    close(f.x, q * 1200.0 * cx, "X");
    close(f.y, -q * 3900.0 * cy, "Y");
    close(f.n, -q * 3900.0 * 329.6 * cn, "N");
    // Heading 90° (east) with wind from north: the wind comes from the port beam.
    let f = w.forces(20.0, 0.0, 90f64.to_radians(), 0.0, 0.0);
    let [_, cy, _] = w.coefficients(90f64.to_radians());
    close(f.y, 0.5 * 1.225 * 400.0 * 3900.0 * cy, "Y from port");
}

// ---------------------------------------------------------------------------------------------
// Sasaki (2008), seed 001 eqs. 19–21
// ---------------------------------------------------------------------------------------------

/// Worked by hand for container300 (B = 40 m, C_B = 0.625, C_pf = C_B / 0.99 = 0.63131, the
/// file's default) at its 25 kn service speed in H = 3 m head seas, ρ = 1025 kg/m³:
/// F_nB = 12.861 / √(9.80665 · 40) = 0.64936; B_fcp² = 1 / (1 + 2 · 0.36869 · 0.63131)² =
/// 0.46561 (B_fcp = 0.682 > 0.3, so C2 = 2.0); R_AW = 0.46 · ½ · 1025 · 9.80665 ·
/// (1 + 2 · 0.64936^0.8) · 9 · 40 · 0.46561 = 936.2 kN.
#[test]
fn sasaki_added_resistance_worked_example() {
    let ship = Ship::load("container300", "full").unwrap();
    let w = &ship.waves;
    let v = 25.0 * 1852.0 / 3600.0;
    let r = w.added_resistance_head(v, 3.0);
    println!("R_AW = {r:.1} N");
    assert!((r - 936_196.44).abs() < 1.0, "R_AW {r}");
    // At rest only the 1 of (1 + C2 F_nB^0.8) remains.
    let r0 = w.added_resistance_head(0.0, 3.0);
    let d = 1.0 + 2.0 * (1.0 - 0.625 / 0.99) * (0.625 / 0.99);
    close(
        r0,
        0.46 * 0.5 * 1025.0 * G * 9.0 * 40.0 / (d * d),
        "R_AW at rest",
    );
    // With the Sasaki surge setting the head-sea surge force is −R_AW, following seas 0.
    let text = include_str!("../../../ships/container300.toml")
        .replace("[wind]", "[waves]\nsurge = \"sasaki\"\n\n[wind]");
    let s = shipdyn::ShipFile::from_toml(&text, "sasaki")
        .unwrap()
        .build("full")
        .unwrap();
    let head = s.waves.forces(3.0, 0.0, 0.0, v);
    close(head.x, -936_196.437_303_582, "surge in head seas");
    let following = s.waves.forces(3.0, std::f64::consts::PI, 0.0, v);
    assert!(following.x.abs() < 1e-6 * 936e3, "{}", following.x);
    // Heading east into waves from the east is head seas too; from the north it is beam seas.
    let east = std::f64::consts::FRAC_PI_2;
    close(
        s.waves.forces(3.0, east, east, v).x,
        -936_196.437_303_582,
        "head seas, heading 090",
    );
    close(
        s.waves.forces(3.0, 0.0, east, v).x,
        -0.5 * 936_196.437_303_582,
        "beam seas, heading 090",
    );
    let beam = s.waves.forces(3.0, std::f64::consts::FRAC_PI_2, 0.0, v);
    close(
        beam.x,
        -0.5 * 936_196.437_303_582,
        "surge in beam seas (our (1+cos)/2)",
    );
}

// ---------------------------------------------------------------------------------------------
// Ankudinov & Jakobsen, seed 000 eq. 36
// ---------------------------------------------------------------------------------------------

/// KVLCC2 (seed 000 Table 1: L_WL 325.5 m, B 58 m, T 20.8 m, C_B 0.810; ρ 1025 kg/m³) in
/// H = 2 m waves from 30° on the starboard bow, heading north: the waves travel toward
/// β = 30° + 180° = 210° relative to the bow; f = 1 (T / 2H = 5.2 > π/2).
/// X = 0.0388 ρ g B C_B H² cos β = −63.5 kN, Y = 0.0388 ρ g L H² sin β = −254 kN,
/// N = −0.125 ρ g L T H² cos β sin β − 0.03 Y L.
#[test]
fn ankudinov_jakobsen_drift_worked_example() {
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let w = &ship.waves;
    let (rho, l, b, t, cb, h) = (1025.0, 325.5, 58.0, 20.8, 0.810, 2.0);
    let beta = 210f64.to_radians();
    let rgh = rho * G * h * h;
    let x = 0.0388 * rgh * b * cb * beta.cos();
    let y = 0.0388 * rgh * l * beta.sin();
    let n = -0.125 * rgh * l * t * beta.cos() * beta.sin() - 0.03 * y * l;
    println!("X {x:.0} N, Y {y:.0} N, N {n:.0} N m");
    let f = w.forces(h, 30f64.to_radians(), 0.0, 7.0);
    close(f.x, x, "X_WD");
    close(f.y, y, "Y_WD");
    close(f.n, n, "N_WD");
    assert!(
        (x + 63.5e3).abs() < 0.1e3 && (y + 254.0e3).abs() < 1.0e3,
        "{x} {y}"
    );
    // Same sea relative to the ship when both heading and wave direction turn by 90°.
    let g = w.forces(h, 120f64.to_radians(), 90f64.to_radians(), 7.0);
    close(g.x, x, "X_WD rotated");
    close(g.y, y, "Y_WD rotated");
    // Draught factor f = sin²(min(T/2H, π/2)) (the module's documented reading): a 20 m sea
    // is taller than T/π, so f = sin²(0.52) there.
    let f20 = w.draught_factor(20.0);
    close(f20, (20.8f64 / 40.0).sin().powi(2), "f at H = 20 m");
    close(w.draught_factor(2.0), 1.0, "f at H = 2 m");
    let big = w.forces(20.0, 30f64.to_radians(), 0.0, 7.0);
    close(
        big.y,
        0.0388 * rho * G * 400.0 * f20 * l * beta.sin(),
        "Y_WD at H = 20 m",
    );
}

/// The waterline length of `[waves]` follows each scale's L_pp (`for_lpp_m = 320`): the 7 m
/// model's is 325.5 × 7/320 m, not the ship's 325.5 m. Then eq. 36 obeys Froude scaling: in
/// the sea scaled by λ = 320/7 (H/λ) the model's drift forces are the ship's / λ³ and its yaw
/// moment / λ⁴, times the density ratio 1000/1025. The sway force holds only ρ, L_WL and H and
/// scales exactly on the model as filed; surge and yaw also hold B and T, which the model file
/// gives to three digits (1.27 m, 0.46 m for 58/λ = 1.2688 m, 20.8/λ = 0.4550 m), so they are
/// compared on the model with B and T of exactly 58/λ and 20.8/λ.
#[test]
fn wave_drift_of_the_model_is_froude_scaled() {
    let full = Ship::load("kvlcc2", "full").unwrap();
    let model = Ship::load("kvlcc2", "model").unwrap();
    let lambda: f64 = 320.0 / 7.0;
    assert_eq!(full.waves.lwl, 325.5);
    close(model.waves.lwl, 325.5 / lambda, "model L_WL");
    let mut exact = model.waves;
    exact.beam = 58.0 / lambda;
    exact.draft = 20.8 / lambda;
    let density = 1000.0 / 1025.0;
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    for (h, from_deg) in [(2.0, 30.0), (4.0, 100.0), (6.0, 160.0)] {
        let (from, psi) = (f64::to_radians(from_deg), 0.3);
        let f = full.waves.forces(h, from, psi, 7.0);
        let (hm, vm) = (h / lambda, 7.0 / lambda.sqrt());
        let m = model.waves.forces(hm, from, psi, vm);
        let e = exact.forces(hm, from, psi, vm);
        let s3 = density / lambda.powi(3);
        assert!(rel(m.y, f.y * s3) < 1e-12, "Y: {} vs {}", m.y, f.y * s3);
        assert!(rel(e.x, f.x * s3) < 1e-12, "X: {} vs {}", e.x, f.x * s3);
        let n = f.n * s3 / lambda;
        assert!(rel(e.n, n) < 1e-12, "N: {} vs {n}", e.n);
        // The model as filed: its surge force within its three-digit B (the yaw moment's two
        // terms nearly cancel in some seas, so its 1 % larger T moves N by up to 7 %).
        assert!(rel(m.x, f.x * s3) < 2e-3, "{m:?} {f:?}");
    }
}

/// `[waves]`: L_WL within 0.8..1.2 L_pp at the scale it belongs to (both ends accepted), and in
/// a file with several scales a waterline length needs the L_pp it belongs to.
#[test]
fn waves_block_errors_name_the_field() {
    let base = include_str!("../../../ships/kvlcc2.toml");
    let build = |from: &str, to: &str, scale: &str| {
        assert!(base.contains(from), "{from}");
        shipdyn::ShipFile::from_toml(&base.replace(from, to), "w")
            .unwrap()
            .build(scale)
    };
    let lwl = "lwl_m = 325.5 ";
    for (to, scale, want) in [
        ("lwl_m = 256.0 ", "full", 256.0),
        ("lwl_m = 384.0 ", "model", 384.0 * 7.0 / 320.0),
        ("lwl_m = 256.0 ", "model", 256.0 * 7.0 / 320.0),
        ("lwl_m = 384.0 ", "full", 384.0),
    ] {
        let s = build(lwl, to, scale).unwrap();
        close(s.waves.lwl, want, to);
    }
    for (to, scale) in [
        ("lwl_m = 255.9 ", "full"),
        ("lwl_m = 384.1 ", "model"),
        ("lwl_m = 255.9 ", "model"),
        ("lwl_m = 384.1 ", "full"),
        ("lwl_m = nan ", "full"),
    ] {
        let e = build(lwl, to, scale).unwrap_err().to_string();
        assert!(
            e.contains("invalid waves.lwl_m = ")
                && e.ends_with(
                    "expected 0.8 Lpp <= lwl_m <= 1.2 Lpp (256 to 384 m for Lpp = 320 m)"
                ),
            "{to} {scale}: {e}"
        );
    }
    // The model's own length, written without the L_pp it belongs to, in a two-scale file.
    let e = build(
        "for_lpp_m = 320.0                 # full",
        "# full",
        "model",
    )
    .unwrap_err()
    .to_string();
    assert_eq!(
        e,
        "invalid waves.for_lpp_m = missing: required: the [waves] dimensions are lengths of one \
         scale and this ship has full, model (give the Lpp they belong to, e.g. for_lpp_m = the \
         full-scale lpp_m)"
    );
    for bad in ["0.0", "0.49", "500.1", "inf"] {
        let e = build(
            "for_lpp_m = 320.0                 # full",
            &format!("for_lpp_m = {bad} # full"),
            "full",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("invalid waves.for_lpp_m = ")
                && e.ends_with("expected 0.5 <= for_lpp_m <= 500 m (an Lpp)"),
            "{bad}: {e}"
        );
    }
    // [wind] follows the same rule (its areas are of one scale too).
    let e = build(
        "for_lpp_m = 320.0                 # dimensions",
        "# dimensions",
        "full",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("invalid wind.for_lpp_m = missing: required: the [wind] dimensions"),
        "{e}"
    );
    // A model-scale length given for the model (for_lpp_m = 7) is the same waterline.
    let s = build(
        "lwl_m = 325.5                     # seed 000 Table 1\nfor_lpp_m = 320.0 ",
        "lwl_m = 7.1203125\nfor_lpp_m = 7.0 ",
        "full",
    )
    .unwrap();
    close(s.waves.lwl, 325.5, "L_WL from the model's length");
    // One scale: lwl_m needs no for_lpp_m; without lwl_m the default of an MMG hull (no
    // waterline in its data) is 1.017 Lpp per scale.
    let one = include_str!("../../../ships/container300.toml")
        .replace("[wind]", "[waves]\nlwl_m = 300.0\n\n[wind]");
    let s = shipdyn::ShipFile::from_toml(&one, "one")
        .unwrap()
        .build("full")
        .unwrap();
    assert_eq!(s.waves.lwl, 300.0);
    let s = build(
        "lwl_m = 325.5                     # seed 000 Table 1\nfor_lpp_m = 320.0 ",
        "#",
        "model",
    )
    .unwrap();
    close(s.waves.lwl, 1.017 * 7.0, "default L_WL of the model");
}

// ---------------------------------------------------------------------------------------------
// MMG self-propulsion point (Yasukawa & Yoshimura 2015 set), closed form
// ---------------------------------------------------------------------------------------------

/// Straight ahead at U the MMG surge balance is (1 − t_P) ρ n² D⁴ K_T(J) = ½ ρ L d U² R'_0
/// (X_R = 0 at δ = 0), with J = U (1 − w_P0) / (n D) and K_T = k0 + k1 J + k2 J². That is a
/// quadratic in n: k0 D⁴ n² + k1 U_a D³ n + k2 U_a² D² − ½ L d U² R'_0 / (1 − t_P) = 0. With
/// the published set (k = 0.2931, −0.2753, −0.1385; t_P 0.220; w_P0 0.40; R'_0 0.022) it gives
/// 105.01 rpm at 15.5 kn full scale and 11.85 rps for the 7 m model at 1.179 m/s — the value
/// the reference file quotes. The program solves the balance numerically.
/// One waterline per ship file: without `[waves] lwl_m` the wave forces take the hull's own
/// L_WL (`[hull] lwl_over_lpp` × Lpp of an empirical or Kijima hull), at every scale. The
/// empirical KVLCC2 files give 1.01719 (325.5 m); their waves used 1.017 Lpp (325.44 m) before.
#[test]
fn waves_default_to_the_hulls_waterline() {
    for (name, ratio) in [
        ("kvlcc2-empirical", 1.01719),
        ("kvlcc2-kijima", 1.01719),
        ("container300", 1.0),
        ("container300-kijima", 1.0),
    ] {
        let f = shipdyn::ShipFile::built_in(name).unwrap();
        for scale in f.scale_names() {
            let s = f.build(scale).unwrap();
            let lpp = s.particulars.lpp;
            assert_eq!(s.waves.lwl, ratio * lpp, "{name} {scale}: waves L_WL");
            let hull = match &s.hull {
                shipdyn::ship::Hull::Empirical(h) => h.form.lwl,
                shipdyn::ship::Hull::Kijima(h) => h.base.form.lwl,
                shipdyn::ship::Hull::Mmg(_) => panic!("{name}: an MMG hull"),
            };
            assert_eq!(s.waves.lwl, hull, "{name} {scale}: waves and hull L_WL");
        }
    }
    // Full scale of the KVLCC2 files: 320 × 1.01719 = 325.5008 m, the 325.5 m of seed 000
    // Table 1 to the five decimals of the ratio (1.017 Lpp was 325.44 m).
    let s = shipdyn::ShipFile::built_in("kvlcc2-empirical")
        .unwrap()
        .build("full")
        .unwrap();
    assert!((s.waves.lwl - 325.5).abs() < 1e-3, "{}", s.waves.lwl);
    // An MMG hull has no waterline in its data: 1.017 Lpp (tested above at model scale).
    assert_eq!(shipdyn::forces::waves::DEFAULT_LWL_OVER_LPP, 1.017);
}

#[test]
fn self_propulsion_point_is_the_closed_form_root() {
    let closed = |l: f64, d: f64, dp: f64, u: f64| {
        let (k0, k1, k2, tp, r0) = (0.2931, -0.2753, -0.1385, 0.220, 0.022);
        let ua = u * (1.0 - 0.40);
        let a = k0 * dp.powi(4);
        let b = k1 * ua * dp.powi(3);
        let c = k2 * ua * ua * dp * dp - 0.5 * l * d * u * u * r0 / (1.0 - tp);
        (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a)
    };
    let full = Ship::load("kvlcc2", "full").unwrap();
    let u = 15.5 * 1852.0 / 3600.0;
    let n = full.self_propulsion_rps(u).unwrap();
    let want = closed(320.0, 20.8, 9.86, u);
    println!(
        "full scale: {:.4} rpm (closed form {:.4})",
        n * 60.0,
        want * 60.0
    );
    assert!((n - want).abs() < 1e-6 * want, "{n} vs {want}");
    assert!((want * 60.0 - 105.01).abs() < 0.01);
    let model = Ship::load("kvlcc2", "model").unwrap();
    let n = model.self_propulsion_rps(1.179).unwrap();
    let want = closed(7.0, 0.46, 0.216, 1.179);
    assert!((n - want).abs() < 1e-6 * want, "{n} vs {want}");
    assert!((want - 11.85).abs() < 0.005);
}

// ---------------------------------------------------------------------------------------------
// Power and fuel, seed 001 eqs. 5–9
// ---------------------------------------------------------------------------------------------

/// KVLCC2 with a K_Q polynomial and an engine, for the power chain of seed 001 eqs. 5–9:
/// Q = ρ n² D⁵ K_Q(J), DHP = 2π n Q, BHP = DHP / η_t, ΔFOC = BHP · SFOC. K_Q here is a test
/// polynomial, not a published one: what is checked is the chain, worked by hand.
fn kvlcc2_with_engine() -> Ship {
    let text = include_str!("../../../ships/kvlcc2.toml")
        .replace(
            "k_t = [0.2931, -0.2753, -0.1385]",
            "k_t = [0.2931, -0.2753, -0.1385]\nk_q = [0.0350, -0.0250, -0.0100]",
        )
        .replace(
            "[rudder]\nmodel = \"mmg\"",
            // The file has two scales: the engine is the full-scale ship's.
            "[engine]\ntransmission_efficiency = 0.98\nsfoc_g_kwh = 170.0\nmcr_kw = 27000.0\nscale = \"full\"\n\n[rudder]\nmodel = \"mmg\"",
        );
    let s = shipdyn::ShipFile::from_toml(&text, "kvlcc2 + engine")
        .unwrap()
        .build("full")
        .unwrap();
    assert!(s.engine.is_some());
    s
}

/// An engine is fitted to one ship: in a file with several scales `[engine]` names its scale
/// (a missing or unknown one is an error naming `engine.scale`); the other scales have no
/// engine (no power or fuel there), and their manoeuvres still build. One scale needs no name.
#[test]
fn engine_belongs_to_one_scale() {
    let engine = "[engine]\ntransmission_efficiency = 0.98\nsfoc_g_kwh = 170.0\nmcr_kw = 27000.0\n";
    let with = |extra: &str| {
        include_str!("../../../ships/kvlcc2.toml").replace(
            "[rudder]\nmodel = \"mmg\"",
            &format!("{engine}{extra}\n[rudder]\nmodel = \"mmg\""),
        )
    };
    let build = |text: &str, scale: &str| {
        shipdyn::ShipFile::from_toml(text, "t")
            .unwrap()
            .build(scale)
            .map_err(|e| e.to_string())
    };
    for scale in ["full", "model"] {
        let e = build(&with(""), scale).unwrap_err();
        assert!(
            e.starts_with("invalid engine.scale = missing: required: an engine (its MCR, SFOC and efficiency) is fitted to one ship and this ship has full, model"),
            "{e}"
        );
    }
    let e = build(&with("scale = \"ful\"\n"), "full").unwrap_err();
    assert_eq!(
        e,
        "invalid engine.scale = \"ful\": expected one of this ship's scales: full, model"
    );
    let text = with("scale = \"full\"\n");
    let full = build(&text, "full").unwrap();
    assert_eq!(full.engine.unwrap().mcr, 27e6);
    let model = build(&text, "model").unwrap();
    assert!(model.engine.is_none(), "the model has no engine");
    assert!(shipdyn::propulsion::power(
        &model,
        &shipdyn::environment::Conditions::default(),
        &shipdyn::ShipState::straight(1.179, 0.0, 10.0)
    )
    .is_none());
    // A bad engine value is refused at every scale, its own or not.
    let bad = text.replace("mcr_kw = 27000.0", "mcr_kw = -1.0");
    for scale in ["full", "model"] {
        assert!(build(&bad, scale)
            .unwrap_err()
            .starts_with("invalid engine.mcr_kw = -1"));
    }
    // One scale: no name needed (container300), and a name must be that scale.
    let c = include_str!("../../../ships/container300.toml");
    assert!(build(c, "full").unwrap().engine.is_some());
    let named = c.replace("mcr_kw = 68640.0", "scale = \"full\"\nmcr_kw = 68640.0");
    assert!(build(&named, "full").unwrap().engine.is_some());
}

/// Viscosity is a property of the water: one `[hull] kinematic_viscosity_m2_s` is used at
/// every scale, so a file whose scales are in different water (KVLCC2 in sea water, its
/// basin model in fresh) refuses it; scales in the same water take it.
#[test]
fn one_viscosity_needs_one_water() {
    let text = include_str!("../../../ships/kvlcc2-empirical.toml").replace(
        "lwl_over_lpp = 1.01719",
        "lwl_over_lpp = 1.01719\nkinematic_viscosity_m2_s = 1.05e-6",
    );
    let f = shipdyn::ShipFile::from_toml(&text, "t").unwrap();
    for scale in ["full", "model"] {
        assert_eq!(
            f.build(scale).unwrap_err().to_string(),
            "invalid hull.kinematic_viscosity_m2_s = 1.05e-6: one viscosity for every scale, and \
             the scales are in different water (full 1025 kg/m^3, model 1000 kg/m^3): leave it out \
             (the ITTC 15 C value is then chosen per scale by its density)"
        );
    }
    // The model in sea water too: one water, the value is used at both scales.
    let same = text.replace(
        "rho_kg_m3 = 1000.0          # fresh water in the basin",
        "rho_kg_m3 = 1026.0",
    );
    let f = shipdyn::ShipFile::from_toml(&same, "t").unwrap();
    for scale in ["full", "model"] {
        let s = f.build(scale).unwrap();
        let shipdyn::ship::Hull::Empirical(h) = &s.hull else {
            panic!("empirical hull")
        };
        assert_eq!(h.form.nu, 1.05e-6, "{scale}");
    }
    // Without the field each scale takes its own water's value.
    let f = shipdyn::ShipFile::built_in("kvlcc2-empirical").unwrap();
    for (scale, nu) in [("full", 1.1892e-6), ("model", 1.1386e-6)] {
        let s = f.build(scale).unwrap();
        let shipdyn::ship::Hull::Empirical(h) = &s.hull else {
            panic!("empirical hull")
        };
        assert_eq!(h.form.nu, nu, "{scale}");
    }
}

#[test]
fn power_chain_worked_by_hand() {
    use shipdyn::environment::Conditions;
    use shipdyn::propulsion::{fuel_along, power};
    use shipdyn::trajectory::Trajectory;
    use shipdyn::{Orders, ShipState};
    let ship = kvlcc2_with_engine();
    let (u, n) = (7.0, 1.6);
    // Straight ahead the MMG wake is w_P0: J = u (1 − 0.40) / (n D).
    let j = u * 0.6 / (n * 9.86);
    let kq = 0.0350 - 0.0250 * j - 0.0100 * j * j;
    let q = 1025.0 * n * n * 9.86f64.powi(5) * kq;
    let dhp = 2.0 * std::f64::consts::PI * n * q;
    let bhp = dhp / 0.98;
    let fuel_rate = bhp * 170.0e-3 / 3.6e6; // kg/s: g/kWh -> kg/J
    let s = ShipState::straight(u, 0.0, n);
    let p = power(&ship, &Conditions::default(), &s).unwrap();
    println!("J {j:.4}, Q {q:.0} N m, DHP {dhp:.0} W, fuel {fuel_rate:.4} kg/s");
    close(p.torque, q, "torque");
    close(p.delivered_power, dhp, "delivered power");
    close(p.brake_power, bhp, "brake power");
    close(p.fuel_rate, fuel_rate, "fuel rate");

    // Trapezoidal integration over a trajectory from t = 50 s: n = 1.6 then 1.8 rps.
    let mut tr = Trajectory::with_capacity(3);
    let mut fuel = 0.0;
    let mut energy = 0.0;
    let mut prev: Option<(f64, f64, f64)> = None;
    for (t, n) in [(50.0, 1.6), (150.0, 1.8), (300.0, 1.8)] {
        let mut s = ShipState::straight(u, 0.0, n);
        s.t = t;
        tr.push(&s, &Orders { rudder: 0.0, n });
        let p = power(&ship, &Conditions::default(), &s).unwrap();
        if let Some((t0, f0, b0)) = prev {
            fuel += 0.5 * (t - t0) * (f0 + p.fuel_rate);
            energy += 0.5 * (t - t0) * (b0 + p.brake_power);
        }
        prev = Some((t, p.fuel_rate, p.brake_power));
    }
    let f = fuel_along(&ship, &tr, |_| Conditions::default()).unwrap();
    close(f.fuel, fuel, "fuel");
    close(f.mean_brake_power, energy / 250.0, "mean brake power");
    // Fewer than two samples: nothing to integrate.
    let mut one = Trajectory::with_capacity(1);
    one.push(&ShipState::straight(u, 0.0, n), &Orders { rudder: 0.0, n });
    assert!(fuel_along(&ship, &one, |_| Conditions::default()).is_none());
    // Two samples are one trapezoid.
    let mut s1 = ShipState::straight(u, 0.0, n);
    s1.t = 10.0;
    one.push(&s1, &Orders { rudder: 0.0, n });
    let two = fuel_along(&ship, &one, |_| Conditions::default()).unwrap();
    close(two.fuel, 10.0 * fuel_rate, "fuel over one step");
    // Two samples at the same time: no duration, no mean power (0, not NaN).
    let mut same = Trajectory::with_capacity(2);
    same.push(&s1, &Orders { rudder: 0.0, n });
    same.push(&s1, &Orders { rudder: 0.0, n });
    let z = fuel_along(&ship, &same, |_| Conditions::default()).unwrap();
    assert_eq!((z.fuel, z.mean_brake_power), (0.0, 0.0));
    // No K_Q or no engine: no power.
    let plain = Ship::load("kvlcc2", "full").unwrap();
    assert!(power(&plain, &Conditions::default(), &s).is_none());
}

/// The solved propeller speed for a requested speed is the root of the surge balance: in calm
/// water the closed-form root above; in a 30 kn head wind the extra resistance is Isherwood's
/// X at 0° apparent wind (15.5 kn + 30 kn), and the balance still closes.
#[test]
fn rps_for_speed_balances_the_surge_force() {
    use shipdyn::environment::Conditions;
    use shipdyn::propulsion::rps_for_speed;
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let u = 15.5 * 1852.0 / 3600.0;
    let calm = rps_for_speed(&ship, u, &Conditions::default(), 0.0).unwrap();
    close(calm, ship.self_propulsion_rps(u).unwrap(), "calm");
    let wind = Conditions::from_user_units(0.0, 0.0, 30.0, 0.0, 0.0, 0.0).unwrap();
    let n = rps_for_speed(&ship, u, &wind, 0.0).unwrap();
    // Surge balance with wind: (1 − t_P) ρ n² D⁴ K_T(J) = ½ ρ L d U² R'_0 − X_W.
    let w = ship.wind.as_ref().unwrap();
    let xw = w.forces(30.0 * 1852.0 / 3600.0, 0.0, 0.0, u, 0.0).x;
    assert!(xw < 0.0);
    let ua = u * 0.6;
    let j = ua / (n * 9.86);
    let thrust = 0.78 * 1025.0 * n * n * 9.86f64.powi(4) * (0.2931 - 0.2753 * j - 0.1385 * j * j);
    let resistance = 0.5 * 1025.0 * 320.0 * 20.8 * u * u * 0.022 - xw;
    assert!(
        (thrust - resistance).abs() < 1e-6 * resistance,
        "thrust {thrust}, resistance {resistance}"
    );
    assert!(n > calm * 1.01, "{n} vs {calm}");
    // Speeds that are not positive are input errors.
    for bad in [0.0, -1.0, f64::NAN] {
        let e = rps_for_speed(&ship, bad, &Conditions::default(), 0.0).unwrap_err();
        assert!(e.to_string().contains("expected a speed > 0"), "{e}");
    }
    // A propeller that does not push at bollard pull is refused when the ship is built.
    let text = include_str!("../../../ships/kvlcc2.toml").replace(
        "k_t = [0.2931, -0.2753, -0.1385]",
        "k_t = [-0.01, 0.0, 0.0]",
    );
    let e = shipdyn::ShipFile::from_toml(&text, "astern")
        .unwrap()
        .build("full")
        .unwrap_err();
    assert!(e.to_string().contains("k_t[0] > 0"), "{e}");
    // One that pushes only at J below 1e-30: no balance within the rpm searched, an error (not
    // a loop or a NaN).
    let text = include_str!("../../../ships/kvlcc2.toml").replace(
        "k_t = [0.2931, -0.2753, -0.1385]",
        "k_t = [1e-30, -1.0, 0.0]",
    );
    let weak = shipdyn::ShipFile::from_toml(&text, "weak")
        .unwrap()
        .build("full")
        .unwrap();
    let e = rps_for_speed(&weak, u, &Conditions::default(), 0.0).unwrap_err();
    assert!(e.to_string().contains("no propeller speed balances"), "{e}");
    // A hull that is pushed ahead with the propeller stopped (negative resistance): an error.
    // A ship file cannot say so (0 <= r0_prime), so the coefficient is set on the built model,
    // as an identification may.
    let text =
        include_str!("../../../ships/kvlcc2.toml").replace("r0_prime = 0.022", "r0_prime = -0.022");
    let e = shipdyn::ShipFile::from_toml(&text, "pushed")
        .unwrap()
        .build("full")
        .unwrap_err();
    assert!(e.to_string().contains("hull.r0_prime"), "{e}");
    let mut pushed = Ship::load("kvlcc2", "full").unwrap();
    let shipdyn::ship::Hull::Mmg(h) = &mut pushed.hull else {
        panic!("kvlcc2 is an MMG ship")
    };
    h.c.r0_prime = -0.022;
    let e = rps_for_speed(&pushed, u, &Conditions::default(), 0.0).unwrap_err();
    assert!(e.to_string().contains("pushed ahead"), "{e}");
}

/// The total force is the componentwise sum of the sources (`+` and `+=` agree).
#[test]
fn forces_sum_componentwise() {
    use shipdyn::forces::Forces;
    let a = Forces {
        x: 1.5,
        y: -2.0,
        n: 40.0,
    };
    let b = Forces {
        x: 0.25,
        y: 3.0,
        n: -10.0,
    };
    let want = Forces {
        x: 1.75,
        y: 1.0,
        n: 30.0,
    };
    assert_eq!(a + b, want);
    let mut c = a;
    c += b;
    assert_eq!(c, want);
    c += Forces::default();
    assert_eq!(c, want);
}

// ---------------------------------------------------------------------------------------------
// MMG standard method (Yasukawa & Yoshimura 2015), each force worked from the paper's formulas
// ---------------------------------------------------------------------------------------------
//
// The coefficients are read from tests/data/kvlcc2_mmg_reference.toml (the paper's KVLCC2
// set, Tables 1–4, copied into the repo) and the formulas are written out here in the paper's
// own form (eqs. 8, 14–16, 23–46: α_R with an arctangent, u_R with 1/J²), not in the
// rearranged forms the code evaluates, so a slip in either shows.

fn mmg_ref(section: &str, key: &str) -> f64 {
    let v: toml::Value = toml::from_str(include_str!("data/kvlcc2_mmg_reference.toml")).unwrap();
    v[section][key]
        .as_float()
        .unwrap_or_else(|| panic!("reference {section}.{key}"))
}

fn mmg_parts(
    ship: &Ship,
) -> (
    &shipdyn::forces::mmg::MmgHull,
    &shipdyn::forces::mmg::MmgPropeller,
    &shipdyn::forces::mmg::MmgRudder,
) {
    use shipdyn::ship::{Hull, Propeller, Rudder};
    match (&ship.hull, &ship.propeller, &ship.rudder) {
        (Hull::Mmg(h), Propeller::Mmg(p), Rudder::Mmg(r)) => (h, p, r),
        _ => panic!("kvlcc2 is an MMG ship"),
    }
}

/// Eq. 8 with the paper's hull coefficients: (X_H, Y_H, N_H) in N, N m at full scale
/// (ρ 1025, L 320 m, d 20.8 m).
fn mmg_hull_paper(u: f64, v: f64, r: f64) -> [f64; 3] {
    let h = |k: &str| mmg_ref("hull", k);
    let (l, d, rho) = (320.0, 20.8, 1025.0);
    let big_u = (u * u + v * v).sqrt();
    let (vp, rp) = (v / big_u, r * l / big_u);
    let x = -h("R0_prime")
        + h("Xvv") * vp.powi(2)
        + h("Xvr") * vp * rp
        + h("Xrr") * rp.powi(2)
        + h("Xvvvv") * vp.powi(4);
    let y = h("Yv") * vp
        + h("Yr") * rp
        + h("Yvvv") * vp.powi(3)
        + h("Yvvr") * vp.powi(2) * rp
        + h("Yvrr") * vp * rp.powi(2)
        + h("Yrrr") * rp.powi(3);
    let n = h("Nv") * vp
        + h("Nr") * rp
        + h("Nvvv") * vp.powi(3)
        + h("Nvvr") * vp.powi(2) * rp
        + h("Nvrr") * vp * rp.powi(2)
        + h("Nrrr") * rp.powi(3);
    let q = 0.5 * rho * l * d * big_u * big_u;
    [q * x, q * y, q * l * n]
}

#[test]
fn mmg_hull_forces_are_eq_8_with_the_paper_set() {
    use shipdyn::forces::HullModel;
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let (hull, _, _) = mmg_parts(&ship);
    // Drifting to port while turning to starboard, and the mirror with other magnitudes
    // (|r'| = 0.14 and 0.85, below the R'_max = 2 floor).
    for (u, v, r) in [(7.0, -0.6, 0.003), (3.0, 0.9, -0.0083), (7.9, 0.0, 0.0)] {
        let f = hull.hull_forces(u, v, r);
        let [x, y, n] = mmg_hull_paper(u, v, r);
        close(f.x, x, &format!("X_H at {u} {v} {r}"));
        close(f.y, y, &format!("Y_H at {u} {v} {r}"));
        if n != 0.0 {
            close(f.n, n, &format!("N_H at {u} {v} {r}"));
        } else {
            assert_eq!(f.n, 0.0);
        }
    }
    // Straight ahead only the resistance: X_H = −½ ρ L d U² R'_0.
    let f = hull.hull_forces(7.9, 0.0, 0.0);
    close(f.x, -0.5 * 1025.0 * 320.0 * 20.8 * 7.9 * 7.9 * 0.022, "R_0");
    // Beyond |r'| = 2 (r' = 28.6 here) the polynomial is evaluated at U_s = |r| L / 2 and
    // r' = ±2 (the documented floor of Motion::hull_scaling): the same as the paper's
    // formula at a surge speed that gives U = U_s with the same v.
    let (u, v, r) = (0.2, 0.1, 0.01);
    let us = 0.01 * 320.0 / 2.0;
    let f = hull.hull_forces(u, v, r);
    let [x, y, n] = mmg_hull_paper((us * us - v * v).sqrt(), v, r);
    close(f.x, x, "X_H beyond the floor");
    close(f.y, y, "Y_H beyond the floor");
    close(f.n, n, "N_H beyond the floor");
    // At rest and not turning: no hull force.
    assert_eq!(
        hull.hull_forces(0.0, 0.0, 0.0),
        shipdyn::forces::Forces::default()
    );
    // Added masses: m_x = m'_x ½ ρ L² d, m_y alike, J_z = J'_z ½ ρ L⁴ d.
    let q = 0.5 * 1025.0 * 320.0f64.powi(2) * 20.8;
    let a = hull.added_masses(&ship.particulars);
    close(a.mx, mmg_ref("added_mass", "mx_prime") * q, "m_x");
    close(a.my, mmg_ref("added_mass", "my_prime") * q, "m_y");
    close(
        a.jz,
        mmg_ref("added_mass", "Jz_prime") * q * 320.0 * 320.0,
        "J_z",
    );
    close(ship.inertia.mx, a.mx, "inertia m_x");
}

/// Eqs. 14–16: J_P = u (1 − w_P)/(n D_P), (1 − w_P) = (1 − w_P0) [1 + (1 − exp(−C1 |β_P|))
/// (C2 − 1)], β_P = β − x'_P r', C2 by the sign of β_P; T = ρ n² D_P⁴ K_T(J_P),
/// X_P = (1 − t_P) T.
#[test]
fn mmg_propeller_is_eqs_14_to_16_with_the_paper_set() {
    use shipdyn::forces::PropellerModel;
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let (_, prop, _) = mmg_parts(&ship);
    let pr = |k: &str| mmg_ref("propeller", k);
    let (l, dp, rho) = (320.0, 9.86, 1025.0);
    // β_P > 0 (drifting to port, v < 0) and β_P < 0 (drifting to starboard); n = 1.4 rps.
    for (u, v, r, pos) in [(7.0, -0.8, 0.002, true), (6.0, 0.7, -0.001, false)] {
        let n = 1.4;
        let big_u = f64::hypot(u, v);
        let beta = (-v / u).atan();
        let beta_p = beta - pr("xP_prime") * r * l / big_u;
        assert_eq!(beta_p > 0.0, pos);
        let c2 = if pos {
            pr("C2_betaP_pos")
        } else {
            pr("C2_betaP_neg")
        };
        let wake =
            (1.0 - pr("wP0")) * (1.0 + (1.0 - (-pr("C1") * beta_p.abs()).exp()) * (c2 - 1.0));
        let j = u * wake / (n * dp);
        let kt = pr("k0") + pr("k1") * j + pr("k2") * j * j;
        let thrust = rho * n * n * dp.powi(4) * kt;
        let s = prop.propeller(&ship.particulars, u, v, r, n);
        close(s.one_minus_wp, wake, "1 - w_P");
        close(s.j, j, "J_P");
        close(s.kt, kt, "K_T");
        close(s.thrust, thrust, "T");
        close(s.thrust_x, (1.0 - pr("tP")) * thrust, "X_P");
        close(prop.kt(j), kt, "K_T(J)");
    }
    // Straight ahead the wake is w_P0.
    let s = prop.propeller(&ship.particulars, 7.0, 0.0, 0.0, 1.4);
    close(s.one_minus_wp, 1.0 - pr("wP0"), "1 - w_P0");
    // No K_Q in the paper's set: no torque.
    assert!(prop.torque_coefficient(0.5).is_none());
}

/// Eqs. 23–46 in the paper's form for (u, v, r, δ, n) at full scale; returns (X_R, Y_R, N_R).
fn mmg_rudder_paper(
    u: f64,
    v: f64,
    r: f64,
    delta: f64,
    n: f64,
    one_minus_wp: f64,
    kt: f64,
) -> [f64; 3] {
    let rd = |k: &str| mmg_ref("rudder", k);
    let (l, dp, hr, ar, rho) = (320.0, 9.86, 15.80, 112.5, 1025.0);
    let big_u = f64::hypot(u, v);
    let beta = (-v / u).atan();
    let beta_r = beta - rd("lR_prime") * r * l / big_u;
    let gamma = if beta_r < 0.0 {
        rd("gammaR_betaR_neg")
    } else {
        rd("gammaR_betaR_pos")
    };
    let v_r = big_u * gamma * beta_r;
    let eta = dp / hr;
    let j = u * one_minus_wp / (n * dp);
    let slip = 1.0 + rd("kappa") * ((1.0 + 8.0 * kt / (std::f64::consts::PI * j * j)).sqrt() - 1.0);
    let u_r = rd("epsilon") * u * one_minus_wp * (eta * slip * slip + (1.0 - eta)).sqrt();
    let alpha = delta - (v_r / u_r).atan();
    let f_n = 0.5 * rho * ar * rd("f_alpha") * (u_r * u_r + v_r * v_r) * alpha.sin();
    [
        -(1.0 - rd("tR")) * f_n * delta.sin(),
        -(1.0 + rd("aH")) * f_n * delta.cos(),
        -(rd("xR_prime") * l + rd("aH") * rd("xH_prime") * l) * f_n * delta.cos(),
    ]
}

#[test]
fn mmg_rudder_is_eqs_23_to_46_with_the_paper_set() {
    use shipdyn::forces::{PropellerModel, RudderModel};
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let (_, prop, rudder) = mmg_parts(&ship);
    let p = &ship.particulars;
    // β_R < 0 and β_R > 0 (both flow-straightening coefficients), rudder to starboard and to
    // port, and propellers loaded so hard (J = 0.004 and 4e-5, below the code's J = 0.01 switch
    // to its form without 1/J²) that the slipstream dominates.
    for (u, v, r, delta_deg, n) in [
        (7.0, 0.4, 0.001, 20.0f64, 1.4),
        (7.0, -0.5, 0.002, -15.0, 1.4),
        (5.0, -0.2, -0.003, 35.0, 1.0),
        (0.1, 0.02, 0.0001, 25.0, 1.5),
        (1e-3, 0.0, 0.0, -30.0, 1.5),
    ] {
        let s = prop.propeller(p, u, v, r, n);
        let delta: f64 = delta_deg.to_radians();
        let want = mmg_rudder_paper(u, v, r, delta, n, s.one_minus_wp, s.kt);
        let got = rudder.rudder_forces(p, BodyVelocity::new(u, v, r), delta, &s);
        let what = format!(
            "rudder at u {u} v {v} r {r} delta {delta_deg} n {n} (J {:.4})",
            s.j
        );
        close(got.x, want[0], &format!("X_R, {what}"));
        close(got.y, want[1], &format!("Y_R, {what}"));
        close(got.n, want[2], &format!("N_R, {what}"));
    }
    // A windmilling propeller (K_T < 0 at J = 2.1) adds no slipstream (the module's documented
    // choice; the paper's square root would slow the flow): u_R = ε u (1 − w_P), eq. with κ = 0.
    let (u, n, delta) = (7.0, 0.2, 10f64.to_radians());
    let s = prop.propeller(p, u, 0.0, 0.0, n);
    assert!(s.kt < 0.0, "K_T {}", s.kt);
    let eps = mmg_ref("rudder", "epsilon");
    let u_r = eps * u * s.one_minus_wp;
    let f_n = 0.5 * 1025.0 * 112.5 * mmg_ref("rudder", "f_alpha") * u_r * u_r * delta.sin();
    let got = rudder.rudder_forces(p, BodyVelocity::new(u, 0.0, 0.0), delta, &s);
    close(
        got.y,
        -(1.0 + mmg_ref("rudder", "aH")) * f_n * delta.cos(),
        "Y_R windmilling",
    );
    // At rest (u = v = r = 0) the rudder gives no force, whatever the propeller does: the
    // code scales the rudder inflow with the hull's speed and has none there.
    let s = prop.propeller(p, 0.0, 0.0, 0.0, 0.0);
    assert_eq!(
        rudder.rudder_forces(p, BodyVelocity::new(0.0, 0.0, 0.0), delta, &s),
        shipdyn::forces::Forces::default()
    );
    // Beyond the hull floor (|r'| = 14 > 2): U_s = |r| L / 2 and the drift angle replaced by
    // −v/U_s (documented in the module): v_R = U_s γ_R (−v/U_s − l'_R · 2).
    let (u, v, r) = (0.2, 0.1, 0.01);
    let us = r * 320.0 / 2.0;
    let s = prop.propeller(p, u, v, r, 0.0);
    let beta_r = -v / us - mmg_ref("rudder", "lR_prime") * 2.0;
    assert!(beta_r > 0.0);
    let v_r = us * mmg_ref("rudder", "gammaR_betaR_pos") * beta_r;
    let u_r = eps * u * s.one_minus_wp; // n = 0: J = 0, no slipstream
    let alpha = delta - (v_r / u_r).atan();
    let f_n =
        0.5 * 1025.0 * 112.5 * mmg_ref("rudder", "f_alpha") * (u_r * u_r + v_r * v_r) * alpha.sin();
    let got = rudder.rudder_forces(p, BodyVelocity::new(u, v, r), delta, &s);
    close(
        got.y,
        -(1.0 + mmg_ref("rudder", "aH")) * f_n * delta.cos(),
        "Y_R beyond the floor",
    );
}

/// Isherwood's regression at a row with the A5 (C/L) term (170°, Table 1: A0 −2.707,
/// A1 3.97, A2 −0.175, A3 0.126, A5 1.81; B0 0.125, B2 0.046, B3 −0.012; C0 0.0851,
/// C2 −0.0122, C3 0.0025, C5 −0.220) and at 0° and 180° (C_Y = C_N = 0 by symmetry; the end
/// rows of the table).
const ROW_170: Row = (
    170.0,
    [-2.707, 3.97, -0.175, 0.126, 0.0, 1.81, 0.0],
    [0.125, 0.0, 0.046, -0.012, 0.0, 0.0, 0.0],
    [0.0851, 0.0, -0.0122, 0.0025, 0.0, -0.220],
);

#[test]
fn isherwood_stern_rows_and_ends() {
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let w = ship.wind.as_ref().unwrap();
    let (deg, a, b, c) = ROW_170;
    let want = isherwood_kvlcc2(&a, &b, &c);
    let got = w.coefficients(deg.to_radians());
    for k in 0..3 {
        close(got[k], want[k], &format!("coefficient {k} at 170 deg"));
    }
    // 0°: A0 2.152, A1 −5.00, A2 0.243, A3 −0.164; 180°: A0 −2.529, A1 3.76, A2 −0.174,
    // A3 0.128, A5 1.55 (Table 1); both with B = C = 0.
    let head = isherwood_kvlcc2(
        &[2.152, -5.00, 0.243, -0.164, 0.0, 0.0, 0.0],
        &[0.0; 7],
        &[0.0; 6],
    );
    let stern = isherwood_kvlcc2(
        &[-2.529, 3.76, -0.174, 0.128, 0.0, 1.55, 0.0],
        &[0.0; 7],
        &[0.0; 6],
    );
    assert_eq!(w.coefficients(0.0), head);
    for g in [std::f64::consts::PI, 4.0] {
        let got = w.coefficients(g);
        close(got[0], stern[0], "C_X at 180 deg (and clamped beyond)");
        assert_eq!((got[1], got[2]), (0.0, 0.0));
    }
    // Head wind resists (C_X < 0), following wind pushes.
    assert!(head[0] < 0.0 && stern[0] > 0.0, "{head:?} {stern:?}");
    // Calm air on a ship at rest: no force (and no NaN from the angle of a zero vector).
    assert_eq!(
        w.forces(0.0, 1.0, 0.3, 0.0, 0.0),
        shipdyn::forces::Forces::default()
    );
}

/// The defaults of the wind block and the model-scale conversion, against Isherwood's
/// regression worked here: container300 gives L_OA but no A_SS, C, S or M (defaults 0.2 A_L,
/// ½ L_OA, L_OA + 2 A_L/L_OA, 1); the KVLCC2 model scales the full-scale areas by (7/320)²
/// and lengths by 7/320 (`for_lpp_m = 320`), which leaves every ratio but 2 A_T/B² unchanged.
#[test]
fn isherwood_defaults_and_model_scale() {
    let (deg, a, b, c) = ROWS[2];
    let ship = Ship::load("container300", "full").unwrap();
    let w = ship.wind.as_ref().unwrap();
    let (at, al, loa, beam) = (1052.18, 8284.25, 299.85, ship.particulars.beam);
    let (ass, cc, m, s) = (0.2 * al, 0.5 * loa, 1.0, loa + 2.0 * al / loa);
    let x = [
        2.0 * al / (loa * loa),
        2.0 * at / (beam * beam),
        loa / beam,
        s / loa,
        cc / loa,
    ];
    let cx =
        -(a[0] + a[1] * x[0] + a[2] * x[1] + a[3] * x[2] + a[4] * x[3] + a[5] * x[4] + a[6] * m);
    let cy = b[0]
        + b[1] * x[0]
        + b[2] * x[1]
        + b[3] * x[2]
        + b[4] * x[3]
        + b[5] * x[4]
        + b[6] * ass / al;
    let cn = c[0] + c[1] * x[0] + c[2] * x[1] + c[3] * x[2] + c[4] * x[3] + c[5] * x[4];
    let got = w.coefficients(deg.to_radians());
    close(got[0], cx, "container300 C_X at 150");
    close(got[1], cy, "container300 C_Y at 150");
    close(got[2], cn, "container300 C_N at 150");
    assert_eq!(
        (w.frontal_area, w.lateral_area, w.loa, w.rho_air),
        (at, al, loa, 1.225)
    );

    let full = Ship::load("kvlcc2", "full").unwrap();
    let model = Ship::load("kvlcc2", "model").unwrap();
    let (wf, wm) = (full.wind.as_ref().unwrap(), model.wind.as_ref().unwrap());
    let lambda: f64 = 7.0 / 320.0;
    close(wm.frontal_area, 1200.0 * lambda * lambda, "model A_T");
    close(wm.lateral_area, 3900.0 * lambda * lambda, "model A_L");
    close(wm.loa, 1.03 * 7.0, "model L_OA");
    // The model's beam (1.27 m) is not exactly 58 m × 7/320, so only 2 A_T/B² moves.
    for (deg, a, b, c) in ROWS {
        let (at, al, ass, cc, loa) = (
            1200.0 * lambda * lambda,
            3900.0 * lambda * lambda,
            1000.0 * lambda * lambda,
            180.0 * lambda,
            1.03 * 7.0,
        );
        let s = loa + 2.0 * al / loa;
        let x = [
            2.0 * al / (loa * loa),
            2.0 * at / (1.27 * 1.27),
            loa / 1.27,
            s / loa,
            cc / loa,
        ];
        let cx = -(a[0]
            + a[1] * x[0]
            + a[2] * x[1]
            + a[3] * x[2]
            + a[4] * x[3]
            + a[5] * x[4]
            + a[6] * 1.0);
        let cy = b[0]
            + b[1] * x[0]
            + b[2] * x[1]
            + b[3] * x[2]
            + b[4] * x[3]
            + b[5] * x[4]
            + b[6] * ass / al;
        let cn = c[0] + c[1] * x[0] + c[2] * x[1] + c[3] * x[2] + c[4] * x[3] + c[5] * x[4];
        let got = wm.coefficients(deg.to_radians());
        close(got[0], cx, &format!("model C_X at {deg}"));
        close(got[1], cy, &format!("model C_Y at {deg}"));
        close(got[2], cn, &format!("model C_N at {deg}"));
        let full = wf.coefficients(deg.to_radians());
        assert!(
            (got[0] - full[0]).abs() < 0.01,
            "{deg}: {got:?} vs {full:?}"
        );
    }
    // A given L_OA and perimeter S scale with the model too (S enters through A4 S/L).
    let text = include_str!("../../../ships/kvlcc2.toml").replace(
        "mast_groups = 1.0",
        "mast_groups = 2.0\nloa_m = 330.0\nlateral_perimeter_m = 420.0",
    );
    let file = shipdyn::ShipFile::from_toml(&text, "kvlcc2 + S").unwrap();
    let (f, m) = (
        file.build("full").unwrap().wind.unwrap(),
        file.build("model").unwrap().wind.unwrap(),
    );
    close(m.loa, 330.0 * lambda, "model L_OA given");
    let (deg, a, _, _) = ROWS[1];
    // C_X at 90°: −(A0 + A4 S/L + A6 M), with A1–A3, A5 = 0 in that row.
    close(
        f.coefficients(deg.to_radians())[0],
        -(a[0] + a[4] * 420.0 / 330.0 + a[6] * 2.0),
        "C_X at 90 with S and M given",
    );
    close(
        m.coefficients(deg.to_radians())[0],
        f.coefficients(deg.to_radians())[0],
        "model C_X with S given",
    );
}

/// Every field of the wind block is checked, with its name and the allowed range in the
/// message; the range ends themselves are accepted (A_SS = 0, A_SS = A_L, C = L_OA, M = 0).
#[test]
fn wind_block_errors_name_the_field() {
    let base = include_str!("../../../ships/kvlcc2.toml");
    let build = |from: &str, to: &str| {
        assert!(base.contains(from), "{from}");
        shipdyn::ShipFile::from_toml(&base.replace(from, to), "w")
            .unwrap()
            .build("full")
    };
    for (from, to, field) in [
        (
            "frontal_area_m2 = 1200.0",
            "frontal_area_m2 = 0.0",
            "wind.frontal_area_m2",
        ),
        (
            "lateral_area_m2 = 3900.0",
            "lateral_area_m2 = -1.0",
            "wind.lateral_area_m2",
        ),
        (
            "lateral_area_m2 = 3900.0",
            "lateral_area_m2 = nan",
            "wind.lateral_area_m2",
        ),
        ("for_lpp_m = 320.0", "for_lpp_m = 0.0", "wind.for_lpp_m"),
        (
            "mast_groups = 1.0",
            "mast_groups = 1.0\nloa_m = 0.0",
            "wind.loa_m",
        ),
        (
            "mast_groups = 1.0",
            "mast_groups = 1.0\nlateral_perimeter_m = 0.0",
            "wind.lateral_perimeter_m",
        ),
        (
            "mast_groups = 1.0",
            "mast_groups = 1.0\nrho_air_kg_m3 = 0.0",
            "wind.rho_air_kg_m3",
        ),
        (
            "centroid_from_bow_m = 180.0",
            "centroid_from_bow_m = 0.0",
            "wind.centroid_from_bow_m",
        ),
        (
            "centroid_from_bow_m = 180.0",
            "centroid_from_bow_m = 330.0",
            "wind.centroid_from_bow_m",
        ),
        (
            "superstructure_area_m2 = 1000.0",
            "superstructure_area_m2 = 3901.0",
            "wind.superstructure_area_m2",
        ),
        (
            "superstructure_area_m2 = 1000.0",
            "superstructure_area_m2 = -1.0",
            "wind.superstructure_area_m2",
        ),
        (
            "mast_groups = 1.0",
            "mast_groups = -1.0",
            "wind.mast_groups",
        ),
        ("mast_groups = 1.0", "mast_groups = nan", "wind.mast_groups"),
    ] {
        let e = build(from, to).unwrap_err().to_string();
        assert!(e.contains(field), "{to}: {e}");
    }
    for (from, to) in [
        (
            "superstructure_area_m2 = 1000.0",
            "superstructure_area_m2 = 0.0",
        ),
        (
            "superstructure_area_m2 = 1000.0",
            "superstructure_area_m2 = 3900.0",
        ),
        ("centroid_from_bow_m = 180.0", "centroid_from_bow_m = 329.6"),
        ("mast_groups = 1.0", "mast_groups = 0.0"),
    ] {
        let s = build(from, to).unwrap_or_else(|e| panic!("{to}: {e}"));
        assert!(s.wind.is_some());
    }
}

/// Every MMG coefficient must be finite, added masses ≥ 0 (0 allowed), 0 ≤ t_P, w_P0 < 1
/// and f_α > 0; each error names its block and field.
#[test]
fn mmg_block_errors_name_the_field() {
    let base = include_str!("../../../ships/kvlcc2.toml");
    let build = |from: &str, to: &str| {
        assert!(base.contains(from), "{from}");
        shipdyn::ShipFile::from_toml(&base.replace(from, to), "m")
            .unwrap()
            .build("full")
    };
    for (from, to, field) in [
        ("y_vvr = 0.379", "y_vvr = nan", "hull.y_vvr"),
        ("n_rrr = -0.013", "n_rrr = inf", "hull.n_rrr"),
        ("mx_prime = 0.022", "mx_prime = -0.001", "hull.mx_prime"),
        ("jz_prime = 0.011", "jz_prime = -0.011", "hull.jz_prime"),
        ("c1 = 2.0", "c1 = nan", "propeller.c1"),
        ("t_p = 0.220", "t_p = 1.0", "propeller.t_p"),
        ("t_p = 0.220", "t_p = -0.1", "propeller.t_p"),
        ("w_p0 = 0.40", "w_p0 = 1.0", "propeller.w_p0"),
        ("kappa = 0.50", "kappa = nan", "rudder.kappa"),
        ("f_alpha = 2.747", "f_alpha = 0.0", "rudder.f_alpha"),
        ("f_alpha = 2.747", "f_alpha = -2.0", "rudder.f_alpha"),
    ] {
        let e = build(from, to).unwrap_err().to_string();
        assert!(e.contains(field), "{to}: {e}");
    }
    for (from, to) in [
        ("mx_prime = 0.022", "mx_prime = 0.0"),
        ("t_p = 0.220", "t_p = 0.0"),
        ("w_p0 = 0.40", "w_p0 = 0.0"),
    ] {
        build(from, to).unwrap_or_else(|e| panic!("{to}: {e}"));
    }
}

/// The MMG coefficients have generous ranges (mmg.rs says what they are based on): a wild
/// value is an input error naming the field, the value and the range (X'_rr = 5, a slipped
/// decimal point, used to end as a diverged run); both ends of a range are accepted. The
/// empirical propeller's own K_T, K_Q have the MMG propeller's ranges.
#[test]
fn mmg_coefficient_ranges() {
    let base = include_str!("../../../ships/kvlcc2.toml");
    let build = |text: &str, from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        shipdyn::ShipFile::from_toml(&text.replace(from, to), "m")
            .unwrap()
            .build("full")
    };
    for (from, to, message) in [
        (
            "x_rr = 0.011",
            "x_rr = 5.0",
            "invalid hull.x_rr = 5: expected -2 <= x_rr <= 2",
        ),
        (
            "x_rr = 0.011",
            "x_rr = -2.01",
            "invalid hull.x_rr = -2.01: expected -2 <= x_rr <= 2",
        ),
        (
            "y_v = -0.315",
            "y_v = 1e308",
            "invalid hull.y_v = 1e308: expected -2 <= y_v <= 2",
        ),
        (
            "y_vvv = -1.607",
            "y_vvv = -10.01",
            "invalid hull.y_vvv = -10.01: expected -10 <= y_vvv <= 10",
        ),
        (
            "n_rrr = -0.013",
            "n_rrr = 10.01",
            "invalid hull.n_rrr = 10.01: expected -10 <= n_rrr <= 10",
        ),
        (
            "my_prime = 0.223",
            "my_prime = 2.5",
            "invalid hull.my_prime = 2.5: expected 0 <= my_prime <= 2",
        ),
        (
            "r0_prime = 0.022",
            "r0_prime = -0.001",
            "invalid hull.r0_prime = -0.001: expected 0 <= r0_prime <= 0.2",
        ),
        (
            "k_t = [0.2931,",
            "k_t = [1.5,",
            "invalid propeller.k_t[0] = 1.5: expected 0 <= k_t[0] <= 1",
        ),
        (
            "-0.2753, -0.1385]",
            "-0.2753, -3.0]",
            "invalid propeller.k_t[2] = -3: expected -2 <= k_t[2] <= 2",
        ),
        (
            "c1 = 2.0",
            "c1 = 20.0",
            "invalid propeller.c1 = 20: expected 0 <= c1 <= 10",
        ),
        (
            "xp_prime = -0.48",
            "xp_prime = 0.48",
            "invalid propeller.xp_prime = 0.48: expected -0.6 <= xp_prime <= 0",
        ),
        (
            "c2_beta_neg = 1.1",
            "c2_beta_neg = 1.1\nk_q = [0.5, 0.0, 0.0]",
            "invalid propeller.k_q[0] = 0.5: expected 0 <= k_q[0] <= 0.2",
        ),
        (
            "epsilon = 1.09",
            "epsilon = 30.0",
            "invalid rudder.epsilon = 30: expected 0.1 <= epsilon <= 3",
        ),
        (
            "f_alpha = 2.747",
            "f_alpha = 27.47",
            "invalid rudder.f_alpha = 27.47: expected 0 <= f_alpha <= 7",
        ),
        (
            "kappa = 0.50",
            "kappa = nan",
            "invalid rudder.kappa = NaN: expected 0 <= kappa <= 1",
        ),
        (
            "xr_prime = -0.500",
            "xr_prime = -0.2",
            "invalid rudder.xr_prime = -0.2: expected -0.6 <= xr_prime <= -0.3",
        ),
    ] {
        let e = build(base, from, to).unwrap_err().to_string();
        assert_eq!(e, message, "{to}");
    }
    for (from, to) in [
        ("x_rr = 0.011", "x_rr = 2.0"),
        ("x_rr = 0.011", "x_rr = -2.0"),
        ("y_vvv = -1.607", "y_vvv = -10.0"),
        ("n_rrr = -0.013", "n_rrr = 10.0"),
        ("r0_prime = 0.022", "r0_prime = 0.0"),
        ("k_t = [0.2931,", "k_t = [1.0,"),
        ("epsilon = 1.09", "epsilon = 3.0"),
        ("f_alpha = 2.747", "f_alpha = 7.0"),
        (
            "c2_beta_neg = 1.1",
            "c2_beta_neg = 1.1\nk_q = [0.2, -1.0, -1.0]",
        ),
        (
            "c2_beta_neg = 1.1",
            "c2_beta_neg = 1.1\nk_q = [0.0, 1.0, 1.0]",
        ),
    ] {
        build(base, from, to).unwrap_or_else(|e| panic!("{to}: {e}"));
    }
    // K_T(0) = 0 is inside the range's closed end but pushes nothing: refused as before.
    let e = build(base, "k_t = [0.2931,", "k_t = [0.0,").unwrap_err();
    assert!(e.to_string().contains("k_t[0] > 0"), "{e}");
    let emp = include_str!("../../../ships/kvlcc2-empirical.toml");
    for (to, message) in [
        (
            "k_t = [0.3, -0.3, 2.5]",
            "invalid propeller.k_t[2] = 2.5: expected -2 <= k_t[2] <= 2",
        ),
        (
            "k_q = [0.3, -0.03, 0.0]",
            "invalid propeller.k_q[0] = 0.3: expected 0 <= k_q[0] <= 0.2",
        ),
    ] {
        let e = build(
            emp,
            "xp_prime = -0.48 ",
            &format!("{to}\nxp_prime = -0.48 "),
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, message, "{to}");
    }
    // Every bundled ship loads at every scale it has.
    for name in shipdyn::ship::built_in_names() {
        let f = shipdyn::ShipFile::built_in(name).unwrap();
        for scale in f.scale_names() {
            f.build(scale)
                .unwrap_or_else(|e| panic!("{name} {scale}: {e}"));
        }
    }
}

/// All 19 rows of Isherwood's three tables (tests/data/isherwood_1972.csv, transcribed from the
/// paper's tables as tabulated in Fossen's MSS), each at its own angle: a changed entry or
/// sign anywhere in the program's table moves C_X, C_Y or C_N at that angle.
#[test]
fn isherwood_every_table_row() {
    let mut rows: Vec<Row> = (0..19)
        .map(|k| (10.0 * k as f64, [0.0; 7], [0.0; 7], [0.0; 6]))
        .collect();
    let mut seen = 0;
    for line in include_str!("data/isherwood_1972.csv").lines() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        let deg: f64 = f[1].parse().unwrap();
        let k = (deg / 10.0) as usize;
        assert_eq!(rows[k].0, deg);
        let vals: Vec<f64> = f[2..].iter().map(|x| x.parse().unwrap()).collect();
        match f[0] {
            "A" => rows[k].1.copy_from_slice(&vals),
            "B" => rows[k].2.copy_from_slice(&vals),
            "C" => rows[k].3.copy_from_slice(&vals),
            t => panic!("table {t}"),
        }
        seen += 1;
    }
    assert_eq!(seen, 3 * 19);
    let ship = Ship::load("kvlcc2", "full").unwrap();
    let w = ship.wind.as_ref().unwrap();
    for (deg, a, b, c) in &rows {
        let want = isherwood_kvlcc2(a, b, c);
        let got = w.coefficients(deg.to_radians());
        for k in 0..3 {
            close(got[k], want[k], &format!("coefficient {k} at {deg} deg"));
        }
    }
}

/// The solved propeller speed against closed forms far from the design point, and the
/// propellers that cannot balance: the solver brackets by doubling from n = u/D_P and bisects
/// to 1e-14 relative, so its answer must match at any scale.
///
/// - straight ahead with rudder amidships X_R = 0, so the balance is (1 − t_P) ρ n² D⁴ K_T(J)
///   = ½ ρ L d U² R'_0 (the quadratic of `self_propulsion_point_is_the_closed_form_root`);
/// - a constant K_T = k0 gives n = √(½ L d U² R'_0 / ((1 − t_P) D⁴ k0)) in closed form;
/// - a hull without resistance (R'_0 = 0) needs the propeller at zero thrust, K_T(J) = 0.
#[test]
fn rps_for_speed_far_from_the_design_point() {
    use shipdyn::environment::Conditions;
    use shipdyn::propulsion::rps_for_speed;
    let calm = Conditions::default();
    let (k0, k1, k2, tp, r0, wp0) = (0.2931, -0.2753, -0.1385, 0.220, 0.022, 0.40);
    let closed = |l: f64, d: f64, dp: f64, u: f64| {
        let ua = u * (1.0 - wp0);
        let a = k0 * dp.powi(4);
        let b = k1 * ua * dp.powi(3);
        let c = k2 * ua * ua * dp * dp - 0.5 * l * d * u * u * r0 / (1.0 - tp);
        (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a)
    };
    let full = Ship::load("kvlcc2", "full").unwrap();
    let model = Ship::load("kvlcc2", "model").unwrap();
    // Crawling (1 mm/s, n ≈ 2e-4 rps: the tolerance must be relative, not absolute), and
    // model speeds including 0.864 m/s = 4 D_P per second.
    let n = rps_for_speed(&full, 0.001, &calm, 0.0).unwrap();
    close(n, closed(320.0, 20.8, 9.86, 0.001), "full scale at 1 mm/s");
    assert_eq!(0.864f64 % 0.216, 0.0);
    for u in [0.3, 0.864, 1.179, 2.0] {
        let n = rps_for_speed(&model, u, &calm, 0.0).unwrap();
        close(n, closed(7.0, 0.46, 0.216, u), &format!("model at {u} m/s"));
    }
    let variant = |from: &str, to: &str| {
        let text = include_str!("../../../ships/kvlcc2.toml");
        assert!(text.contains(from));
        shipdyn::ShipFile::from_toml(&text.replace(from, to), "variant")
            .unwrap()
            .build("full")
            .unwrap()
    };
    let u = 15.5 * 1852.0 / 3600.0;
    // A weak propeller (K_T = 1e-5): about 250 rps, 300 times the first guess.
    let weak = variant("k_t = [0.2931, -0.2753, -0.1385]", "k_t = [1e-5, 0.0, 0.0]");
    let want = (0.5 * 320.0 * 20.8 * u * u * r0 / ((1.0 - tp) * 9.86f64.powi(4) * 1e-5)).sqrt();
    assert!(want > 200.0, "{want}");
    close(
        rps_for_speed(&weak, u, &calm, 0.0).unwrap(),
        want,
        "weak propeller",
    );
    // No resistance: the propeller turns at the J where K_T = 0.
    let free = variant("r0_prime = 0.022", "r0_prime = 0.0");
    let j0 = (-k1 - (k1 * k1 - 4.0 * k2 * k0).sqrt()) / (2.0 * k2);
    assert!(j0 > 0.7 && j0 < 0.8, "{j0}");
    close(
        rps_for_speed(&free, u, &calm, 0.0).unwrap(),
        u * (1.0 - wp0) / (j0 * 9.86),
        "zero-thrust rps of a hull without resistance",
    );
    // A propeller without thrust (K_T ≡ 0) is refused when the ship is built (issue 13); a
    // nearly dead one (K_T > 0 only below J = 1e-30) gives no balance: an error, not an
    // overflowed n.
    let text = include_str!("../../../ships/kvlcc2.toml")
        .replace("k_t = [0.2931, -0.2753, -0.1385]", "k_t = [0.0, 0.0, 0.0]");
    let e = shipdyn::ShipFile::from_toml(&text, "dead")
        .unwrap()
        .build("full")
        .unwrap_err();
    assert!(e.to_string().contains("k_t[0] > 0"), "{e}");
    let dead = variant(
        "k_t = [0.2931, -0.2753, -0.1385]",
        "k_t = [1e-30, -1.0, 0.0]",
    );
    let e = rps_for_speed(&dead, u, &calm, 0.0).unwrap_err();
    assert!(e.to_string().contains("no propeller speed balances"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// Fujiwara, Ueno & Ikeda (2005)
// ---------------------------------------------------------------------------------------------

/// container300 with `[wind] model = "fujiwara"`: seed 001 Table 1 gives L_OA 299.85 m, B 40 m,
/// A_F 1052.18 m², A_L 8284.25 m²; ASSUMED for the test (the seed gives none): A_OD 5200 m²
/// (A_L less the hull side above water, (D − d) L_OA = 10.28 × 299.85 = 3082 m²), the A_L
/// centroid 153 m from the bow (C = 149.925 − 153 = −3.075 m, just aft of midship), H_C 14.4 m,
/// H_BR 41 m.
fn container300_fujiwara() -> Ship {
    let text = include_str!("../../../ships/container300.toml").replace(
        "[wind]\n",
        "[wind]\nmodel = \"fujiwara\"\nsuperstructure_area_m2 = 5200.0\ncentroid_from_bow_m = 153.0\ncentroid_height_m = 14.4\nbridge_height_m = 41.0\n",
    );
    shipdyn::ShipFile::from_toml(&text, "container300 fujiwara")
        .unwrap()
        .build("full")
        .unwrap()
}

/// Table 3 as printed, and eqs. 7, 8, 12, 14–22, 25 written out here for the ship above:
/// C_CF = 0.404 + 0.368 A_F/(B H_BR) + 0.902 H_BR/L; for 0–90°
/// C_LF = −0.922 + 0.507 A_L/(L B) + 1.162 C/L, C_XLI = 0.458 + 3.245 A_L/(L H_BR) −
/// 2.313 A_F/(B H_BR), C_ALF = −0.585 − 0.906 A_OD/A_L + 3.239 B/L, C_YLI = π A_L/L² + 0.116 +
/// 3.345 A_F/(L B); for 90–180° C_LF = 0.018 − 5.091 B/L + 10.367 H_C/L − 3.011 A_OD/L² −
/// 0.341 A_F/B², C_XLI = −1.901 + 12.727 A_L/(L H_BR) + 24.407 A_F/A_L − 40.310 B/L −
/// 5.481 A_F/(B H_BR), C_ALF = −0.314 − 1.117 A_OD/A_L, C_YLI = π A_L/L² + 0.446 +
/// 2.192 A_OD/L².
fn fujiwara_by_hand(deg: f64) -> [f64; 3] {
    let (l, b, af, al, aod, c, hc, hbr) = (
        299.85,
        40.0,
        1052.18,
        8284.25,
        5200.0,
        149.925 - 153.0,
        14.4,
        41.0,
    );
    let c_cf = 0.404 + 0.368 * af / (b * hbr) + 0.902 * hbr / l;
    let pi_al = std::f64::consts::PI * al / (l * l);
    let (lf, xli, alf, yli) = if deg <= 90.0 {
        (
            -0.922 + 0.507 * al / (l * b) + 1.162 * c / l,
            0.458 + 3.245 * al / (l * hbr) - 2.313 * af / (b * hbr),
            -0.585 - 0.906 * aod / al + 3.239 * b / l,
            pi_al + 0.116 + 3.345 * af / (l * b),
        )
    } else {
        (
            0.018 - 5.091 * b / l + 10.367 * hc / l - 3.011 * aod / (l * l) - 0.341 * af / (b * b),
            -1.901 + 12.727 * al / (l * hbr) + 24.407 * af / al
                - 40.310 * b / l
                - 5.481 * af / (b * hbr),
            -0.314 - 1.117 * aod / al,
            pi_al + 0.446 + 2.192 * aod / (l * l),
        )
    };
    let psi = deg.to_radians();
    let (s, co) = psi.sin_cos();
    let cx = lf * co + xli * (s - 0.5 * s * co * co) * s * co + alf * s * co.powi(3);
    let cy = c_cf * s * s + yli * (co + 0.5 * s * s * co) * s * co;
    let cn = cy * (0.927 * c / l - 0.149 * (psi - std::f64::consts::FRAC_PI_2));
    [cx, cy, cn]
}

#[test]
fn fujiwara_coefficients_for_container300() {
    let ship = container300_fujiwara();
    let w = ship.wind.as_ref().unwrap();
    assert!(w.fujiwara.is_some());
    for deg in [
        0.0, 10.0, 30.0, 60.0, 80.0, 90.0, 100.0, 120.0, 150.0, 170.0, 180.0,
    ] {
        let want = fujiwara_by_hand(deg);
        let got = w.coefficients(f64::to_radians(deg));
        println!(
            "{deg} deg: C_X {:.5} C_Y {:.5} C_N {:.5}",
            want[0], want[1], want[2]
        );
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).abs() <= 1e-9 * want[k].abs().max(1e-9),
                "coefficient {k} at {deg} deg: program {}, source {}",
                got[k],
                want[k]
            );
        }
    }
    // The hand-worked values: head wind C_X = C_LF = −0.58373, following C_X = −C_LF(aft) =
    // 0.56166, beam C_Y = C_CF = 0.76343 with C_N = 0.927 C_CF C/L = −0.00726 (centroid just
    // aft of midship: the bow turns into the wind).
    let round = |x: f64| (x * 1e5).round() / 1e5;
    assert_eq!(round(w.coefficients(0.0)[0]), -0.58373);
    assert_eq!(round(w.coefficients(std::f64::consts::PI)[0]), 0.56166);
    let beam = w.coefficients(std::f64::consts::FRAC_PI_2);
    assert_eq!(
        (round(beam[0]), round(beam[1]), round(beam[2])),
        (0.0, 0.76343, -0.00726)
    );
    // Both regressions meet at 90° (every term but C_CF sin² ψ carries cos ψ).
    let (below, above) = (
        w.coefficients(f64::to_radians(90.0 - 1e-9)),
        w.coefficients(f64::to_radians(90.0 + 1e-9)),
    );
    for k in 0..3 {
        assert!(
            (below[k] - above[k]).abs() < 1e-8,
            "{k}: {below:?} {above:?}"
        );
    }
    // Forces on the ship at rest in a 20 m/s wind from 30° on the starboard bow: X = q A_F C_X
    // (astern), Y = −q A_L C_Y (to port), N = −q A_L L_OA C_N (bow to port, away from the wind).
    let [cx, cy, cn] = fujiwara_by_hand(30.0);
    let q = 0.5 * 1.225 * 400.0;
    let f = w.forces(20.0, f64::to_radians(30.0), 0.0, 0.0, 0.0);
    close(f.x, q * 1052.18 * cx, "X");
    close(f.y, -q * 8284.25 * cy, "Y");
    close(f.n, -q * 8284.25 * 299.85 * cn, "N");
    assert!(f.x < 0.0 && f.y < 0.0 && f.n < 0.0, "{f:?}");
    // The same ship with Isherwood (the default model): the regressions differ (Isherwood's
    // head-wind C_X is −0.32 for these proportions), the conventions agree in sign.
    let ish = Ship::load("container300", "full").unwrap();
    let wi = ish.wind.as_ref().unwrap();
    for deg in [0.0, 30.0, 150.0, 180.0] {
        let (a, b) = (
            wi.coefficients(f64::to_radians(deg)),
            w.coefficients(f64::to_radians(deg)),
        );
        assert_eq!(
            a[0].signum(),
            b[0].signum(),
            "C_X sign at {deg}: {a:?} {b:?}"
        );
    }
    let (a, b) = (wi.coefficients(std::f64::consts::FRAC_PI_2), beam);
    assert!(a[1] > 0.0 && b[1] > 0.0);
}

#[test]
fn fujiwara_needs_its_particulars() {
    let base = include_str!("../../../ships/container300.toml");
    for (extra, want) in [
        ("model = \"fujiwara\"\n", "wind.superstructure_area_m2"),
        (
            "model = \"fujiwara\"\nsuperstructure_area_m2 = 5200.0\ncentroid_from_bow_m = 153.0\ncentroid_height_m = 14.4\n",
            "wind.bridge_height_m",
        ),
        (
            "model = \"fujiwara\"\nsuperstructure_area_m2 = 5200.0\ncentroid_from_bow_m = 153.0\ncentroid_height_m = 44.4\nbridge_height_m = 41.0\n",
            "wind.centroid_height_m",
        ),
        ("model = \"fujiwra\"\n", "wind.model"),
    ] {
        let text = base.replace("[wind]\n", &format!("[wind]\n{extra}"));
        let e = shipdyn::ShipFile::from_toml(&text, "t")
            .unwrap()
            .build("full")
            .unwrap_err()
            .to_string();
        assert!(e.contains(want), "{extra}: {e}");
    }
}
