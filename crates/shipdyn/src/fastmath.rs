//! Inverse tangent for the hot path.
//!
//! The drift angle β = atan2(−v, u) is the one inverse trigonometric function of every
//! right-hand-side evaluation; glibc's `atan2` costs about 140 instructions there (callgrind),
//! a third of the whole evaluation. This is the classic Cephes `atan` scheme (Moshier): reduce
//! |x| to \[0, 0.66\] with atan(x) = π/2 − atan(1/x) above tan(3π/8) and π/4 + atan((x−1)/(x+1))
//! above 0.66, then a 4/5 rational approximation in x², accurate to about 1 ulp. The tests
//! compare it with `f64::atan2` over the whole circle.
//!
//! [`atan2_circle`] takes the same scheme to the left half-plane (the apparent-wind angle of
//! a ship in a following wind), and [`rel_sin_cos`] gives sin and cos of a difference of two
//! angles from the sines and cosines of both, so that a direction fixed in the earth frame
//! (where the wind and the waves come from) costs no trigonometric call per evaluation once
//! its own sine and cosine are known.

// The coefficients are quoted to the digits of their source.
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

pub(crate) const P: [f64; 5] = [
    -8.750_608_600_031_904_122_785e-1,
    -1.615_753_718_733_365_076_637e1,
    -7.500_855_792_314_704_667_340e1,
    -1.228_866_684_490_136_173_410e2,
    -6.485_021_904_942_025_371_773e1,
];
pub(crate) const Q: [f64; 5] = [
    2.485_846_490_142_306_297_962e1,
    1.650_270_098_316_988_542_046e2,
    4.328_810_604_912_902_668_951e2,
    4.853_903_996_359_136_964_868e2,
    1.945_506_571_482_613_964_425e2,
];
pub(crate) const T3P8: f64 = 2.414_213_562_373_095_048_80;
pub(crate) const MOREBITS: f64 = 6.123_233_995_736_766_035_87e-17;

/// atan(x) for finite x.
#[inline]
pub fn atan(x: f64) -> f64 {
    let a = x.abs();
    let (y0, z, extra) = if a > T3P8 {
        (FRAC_PI_2, -1.0 / a, MOREBITS)
    } else if a > 0.66 {
        (FRAC_PI_4, (a - 1.0) / (a + 1.0), 0.5 * MOREBITS)
    } else {
        (0.0, a, 0.0)
    };
    let z2 = z * z;
    let p = (((P[0] * z2 + P[1]) * z2 + P[2]) * z2 + P[3]) * z2 + P[4];
    let q = ((((z2 + Q[0]) * z2 + Q[1]) * z2 + Q[2]) * z2 + Q[3]) * z2 + Q[4];
    let r = y0 + (z * z2 * p / q + z + extra);
    r.copysign(x)
}

/// atan2(y, x) with the usual quadrant rules (x > 0 is the fast, common case).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    if x > 0.0 {
        atan(y / x)
    } else {
        y.atan2(x)
    }
}

/// atan2(y, x) over the whole circle without a libm call where x ≠ 0: [`atan`] of y/x,
/// moved by ±π in the left half-plane (the sign of y decides, so that ±0 gives ±π as
/// `f64::atan2` does). π is added in two parts, [`std::f64::consts::PI`] and the 1.22e-16
/// it lacks, so the result is within one ulp of π of `f64::atan2` (the tests sweep the circle).
/// x = ±0 and NaN go to `f64::atan2`.
#[inline]
pub fn atan2_circle(y: f64, x: f64) -> f64 {
    if x > 0.0 {
        atan(y / x)
    } else if x < 0.0 {
        let z = atan(y / x);
        if y.is_sign_negative() {
            (z - 2.0 * MOREBITS) - std::f64::consts::PI
        } else {
            (z + 2.0 * MOREBITS) + std::f64::consts::PI
        }
    } else {
        y.atan2(x)
    }
}

/// (sin(a − b), cos(a − b)) from (sin a, cos a) and (sin b, cos b): the subtraction formulas,
/// within a few 1e-16 of `(a - b).sin_cos()` (which rounds a − b first, so neither is exact).
#[inline]
pub fn rel_sin_cos(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let ((sa, ca), (sb, cb)) = (a, b);
    (sa * cb - ca * sb, ca * cb + sa * sb)
}

#[cfg(test)]
mod tests {
    /// The left half-plane too: within one ulp of π of `f64::atan2` over the circle, the
    /// signs of zero and the axes as `f64::atan2` gives them.
    #[test]
    fn atan2_circle_matches_std_over_the_circle() {
        let mut worst: f64 = 0.0;
        for k in 0..400_001 {
            let t = -std::f64::consts::PI + k as f64 * (2.0 * std::f64::consts::PI / 400_000.0);
            let (y, x) = t.sin_cos();
            for scale in [1e-3, 1.0, 7.0, 3e5] {
                let ours = super::atan2_circle(scale * y, scale * x);
                let std = (scale * y).atan2(scale * x);
                worst = worst.max((ours - std).abs());
                assert!(ours.abs() <= std::f64::consts::PI, "{t}: {ours}");
            }
        }
        assert!(worst <= 4.5e-16, "max |error| {worst:e}");
        for (y, x) in [
            (0.0, -1.0),
            (-0.0, -1.0),
            (0.0, 1.0),
            (-0.0, 1.0),
            (1.0, 0.0),
            (-1.0, -0.0),
            (0.0, 0.0),
            (-0.0, -0.0),
            (1e-300, -1.0),
            (-1e300, -1e-300),
        ] {
            let (ours, std) = (super::atan2_circle(y, x), f64::atan2(y, x));
            assert!((ours - std).abs() <= 4.5e-16, "({y}, {x}): {ours} vs {std}");
            assert_eq!(
                ours.is_sign_negative(),
                std.is_sign_negative(),
                "({y}, {x})"
            );
        }
        assert!(super::atan2_circle(f64::NAN, -1.0).is_nan());
        assert!(super::atan2_circle(1.0, f64::NAN).is_nan());
    }

    /// The subtraction formulas against the angle difference over a grid of both angles.
    #[test]
    fn rel_sin_cos_is_the_difference() {
        let mut worst: f64 = 0.0;
        for i in 0..361 {
            for j in 0..361 {
                let a = (i as f64 - 180.0).to_radians() * 1.7;
                let b = (j as f64 - 180.0).to_radians() * 1.3;
                let (s, c) = super::rel_sin_cos(a.sin_cos(), b.sin_cos());
                let (ws, wc) = (a - b).sin_cos();
                worst = worst.max((s - ws).abs()).max((c - wc).abs());
            }
        }
        assert!(worst < 2e-15, "max |error| {worst:e}");
    }

    #[test]
    fn matches_std_over_the_circle() {
        let mut worst: f64 = 0.0;
        for k in 0..200_001 {
            let t = -std::f64::consts::PI + k as f64 * (2.0 * std::f64::consts::PI / 200_000.0);
            let (y, x) = t.sin_cos();
            for scale in [1e-3, 1.0, 7.0] {
                let ours = super::atan2(scale * y, scale * x);
                let std = (scale * y).atan2(scale * x);
                worst = worst.max((ours - std).abs());
            }
        }
        assert!(worst < 4e-16, "max |error| {worst:e}");
        for x in [
            0.0, 1e-300, 0.5, 0.66, 0.6600001, 1.0, 2.4142, 2.4143, 1e10, 1e300,
        ] {
            assert!(
                (super::atan(x) - x.atan()).abs()
                    <= 2.0 * f64::EPSILON * x.atan().abs().max(1e-300)
            );
            assert_eq!(super::atan(-x), -super::atan(x));
        }
    }
}
