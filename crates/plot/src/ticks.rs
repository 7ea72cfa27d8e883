//! Axis ticks at 1, 2 and 5 times a power of ten.

/// Tick values covering [min, max] with about `target` intervals, at multiples of 1, 2 or 5 × 10^k.
/// Empty when the range is not finite or not increasing.
pub fn nice_ticks(min: f64, max: f64, target: usize) -> Vec<f64> {
    let Some((nice, exp)) = nice_step_parts(min, max, target) else {
        return Vec::new();
    };
    let step = scale(nice, exp);
    let first = (min / step - 1e-9).ceil();
    let last = (max / step + 1e-9).floor();
    if !(last - first).is_finite() || last - first > 1000.0 {
        return Vec::new();
    }
    // k · nice scaled by an exact power of ten, so that 3 × 0.1 prints and compares as 0.3
    (first as i64..=last as i64)
        .map(|k| scale(k as f64 * nice, exp) + 0.0)
        .collect()
}

fn scale(v: f64, exp: i32) -> f64 {
    if exp >= 0 {
        v * 10f64.powi(exp)
    } else {
        v / 10f64.powi(-exp)
    }
}

/// The tick interval [`nice_ticks`] uses; 0 when the range is degenerate.
pub fn nice_step(min: f64, max: f64, target: usize) -> f64 {
    nice_step_parts(min, max, target).map_or(0.0, |(n, e)| scale(n, e))
}

fn nice_step_parts(min: f64, max: f64, target: usize) -> Option<(f64, i32)> {
    let span = max - min;
    if !(span.is_finite() && span > 0.0) {
        return None;
    }
    let raw = span / target.max(1) as f64;
    let exp = raw.log10().floor() as i32;
    let f = raw / scale(1.0, exp);
    let nice = if f <= 1.0 + 1e-9 {
        1.0
    } else if f <= 2.0 + 1e-9 {
        2.0
    } else if f <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    Some((nice, exp))
}

/// `v` printed with as many decimals as the tick interval `step` needs (at most 6).
pub fn format_tick(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 || step <= 0.0 {
        0
    } else {
        ((-step.log10()).ceil() as usize).min(6)
    };
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_numbers() {
        assert_eq!(
            nice_ticks(0.0, 10.0, 5),
            vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
        );
        assert_eq!(
            nice_ticks(-0.3, 0.3, 6),
            vec![-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]
        );
        assert_eq!(
            nice_ticks(2750.0, 12300.0, 5),
            vec![4000.0, 6000.0, 8000.0, 10000.0, 12000.0]
        );
        assert!(nice_ticks(1.0, 1.0, 5).is_empty());
        assert!(nice_ticks(0.0, f64::INFINITY, 5).is_empty());
    }

    #[test]
    fn labels_have_the_decimals_the_step_needs() {
        assert_eq!(format_tick(0.30000000000000004, 0.1), "0.3");
        assert_eq!(format_tick(-0.0, 0.1), "0.0");
        assert_eq!(format_tick(12000.0, 2000.0), "12000");
        assert_eq!(format_tick(0.025, 0.005), "0.025");
    }
}
