//! The rudder-force coefficients κ and ε freed with five hull derivatives (the MMG KVLCC2,
//! starboard 35° turn and 20/20 zigzag, 1 s samples, antenna 40 m forward / 3 m to starboard).
//!
//! - Noise-free trials: the re-simulation with the steering-gear input history reproduces the
//!   truth, so the fit lands on it (systematic error below 0.01 SE of the nominal noise; with
//!   linear interpolation of the recorded rudder it was up to 0.13 SE).
//! - Noisy trials (GNSS σ 2 m, heading σ 0.2°, ...) from 12 seeds: the errors in units of
//!   the reported SE have mean ≈ 0 and spread ≈ 1 for κ and ε, i.e. no bias and honest SEs.
//!   (The −2.6 / +2.0 SE of κ / ε at seed 2026 is one draw of that spread: κ and ε are
//!   correlated, so they miss together.)

use identify::fit::{identify, Free, Settings};
use identify::model;
use identify::synth::{generate, Manoeuvre};
use identify::trial::Sensors;
use shipdyn::Ship;

const FREE: [&str; 7] = [
    "hull.n_r",
    "hull.n_v",
    "hull.y_v",
    "hull.y_r",
    "hull.n_rrr",
    "rudder.kappa",
    "rudder.epsilon",
];

fn nominal() -> Sensors {
    Sensors {
        antenna_forward: 40.0,
        antenna_starboard: 3.0,
        ..Sensors::default()
    }
}

/// Per coefficient, (estimate − truth) / SE of the nominal noise, for trials generated with
/// the noise `gen` from `seed` and fitted with the nominal σ; and the variance factor.
fn errors_in_se(gen: Sensors, seed: u64) -> (Vec<f64>, f64) {
    let truth = Ship::load("kvlcc2", "full").unwrap();
    let prog = [
        Manoeuvre::turn("turn35_stbd", 35.0, 30.0, 300.0),
        Manoeuvre::zigzag("zigzag20", 20.0, 20.0, true, 30.0, 400.0),
    ];
    let trials = generate(&truth, &prog, &gen, 1.0, seed).unwrap();
    let idx: Vec<usize> = FREE
        .iter()
        .map(|n| model::coefficient_index(n).unwrap())
        .collect();
    let tv: Vec<f64> = idx
        .iter()
        .map(|&k| model::get(&truth, k).unwrap())
        .collect();
    let factors = [1.25, 0.8, 1.2, 0.75, 1.25, 0.85, 1.15];
    let sv: Vec<f64> = tv.iter().zip(factors).map(|(v, f)| v * f).collect();
    let mut start = truth.clone();
    model::set(&mut start, &idx, &sv).unwrap();
    let free = FREE
        .iter()
        .zip(&tv)
        .map(|(n, v)| Free::new(n, (0.3 * v).min(2.0 * v), (0.3 * v).max(2.0 * v)))
        .collect();
    let settings = Settings {
        free,
        ..Settings::default()
    };
    let fit = identify(&start, &trials, &nominal(), &settings).unwrap();
    assert!(
        fit.coefficients.iter().all(|c| c.identifiable),
        "{:?}",
        fit.warnings
    );
    // C = s² (JᵀJ)⁻¹: the SE of the nominal noise is the reported one over s.
    let s = fit.variance_factor.sqrt();
    let z = fit
        .coefficients
        .iter()
        .zip(&tv)
        .map(|(c, t)| (c.estimate - t) / (c.std_error / s))
        .collect();
    (z, fit.variance_factor)
}

#[test]
fn noise_free_trials_identify_the_truth_exactly() {
    let quiet = Sensors {
        position_sigma: 1e-6,
        heading_sigma: 1e-9,
        speed_sigma: 1e-8,
        yaw_rate_sigma: 1e-10,
        ..nominal()
    };
    let (z, s2) = errors_in_se(quiet, 2026);
    eprintln!("noise-free: errors {z:?} SE, s2 {s2:.2e}");
    assert!(s2 < 1e-9, "the re-simulation misses the truth: s2 = {s2:e}");
    for (name, e) in FREE.iter().zip(&z) {
        assert!(e.abs() < 0.01, "{name}: systematic error {e:+.4} SE");
    }
}

#[test]
fn kappa_and_epsilon_errors_are_unbiased_with_unit_spread() {
    let n = 12;
    let mut all = vec![Vec::new(); FREE.len()];
    for seed in 1..=n {
        let (z, s2) = errors_in_se(nominal(), seed);
        assert!((s2 - 1.0).abs() < 0.1, "seed {seed}: s2 {s2}");
        for (a, e) in all.iter_mut().zip(z) {
            a.push(e);
        }
    }
    for (name, z) in FREE.iter().zip(&all) {
        let mean = z.iter().sum::<f64>() / n as f64;
        let sd = (z.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        eprintln!("{name:15} error / SE over {n} seeds: mean {mean:+.2}, sd {sd:.2}");
        // Mean of 12 unit normals: SE 0.29; sample sd of 12: within [0.6, 1.45] at ~98 %.
        assert!(
            mean.abs() < 0.75,
            "{name}: mean error {mean:+.2} SE (a bias)"
        );
        assert!(
            (0.6..1.5).contains(&sd),
            "{name}: spread {sd:.2} SE (SE wrong)"
        );
    }
}
